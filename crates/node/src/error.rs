//! Why a node could not start or run.

use crate::config::ConfigError;

/// A failure of `eompc node` or `eompc sim-node`.
#[derive(Debug)]
pub enum NodeError {
    /// The configuration is invalid.
    Config(ConfigError),
    /// The vehicle parameters are invalid.
    Params(uuv::ParamsError),
    /// The trajectory cannot be built.
    Trajectory(String),
    /// The controller cannot be built.
    Controller(String),
    /// The controller was built for another control period.
    RateMismatch {
        /// The node's rate [Hz].
        rate_hz: f64,
        /// The controller's interval [s].
        interval_s: f64,
    },
    /// The plant cannot be built or stepped.
    Plant(sim::plant::PlantError),
    /// DDS / ROS 2 set-up failed.
    Ros {
        /// What was being created, e.g. `publisher /rexrov2/thrusters/id_0/input`.
        what: String,
        /// The middleware's message.
        reason: String,
    },
    /// Signal handlers or threads could not be set up.
    System {
        /// What was being set up.
        what: &'static str,
        /// The OS error.
        reason: String,
    },
}

impl core::fmt::Display for NodeError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            NodeError::Config(e) => write!(f, "{e}"),
            NodeError::Params(e) => write!(f, "vehicle parameters: {e}"),
            NodeError::Trajectory(e) => write!(f, "trajectory: {e}"),
            NodeError::Controller(e) => write!(f, "controller: {e}"),
            NodeError::RateMismatch { rate_hz, interval_s } => write!(
                f,
                "node rate_hz = {rate_hz} but the controller was built for an interval of {interval_s} s ({} Hz); set one to match the other",
                1.0 / interval_s
            ),
            NodeError::Plant(e) => write!(f, "plant: {e}"),
            NodeError::Ros { what, reason } => write!(f, "ROS 2: cannot create {what}: {reason}"),
            NodeError::System { what, reason } => write!(f, "cannot set up {what}: {reason}"),
        }
    }
}

impl std::error::Error for NodeError {}

impl From<ConfigError> for NodeError {
    fn from(e: ConfigError) -> Self {
        NodeError::Config(e)
    }
}
