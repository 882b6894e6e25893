//! The ROS 2 names the node uses, relative to the vehicle's namespace, and the QoS.
//!
//! On the wire a topic `/<ns>/<name>` is the DDS topic `rt/<ns>/<name>`; the type
//! `pkg/msg/Type` is `pkg::msg::dds_::Type_` (see `rosmsg::Message::dds_type_name`).

use ros2_client::qos::{Durability, History, Reliability, WhenFull};
use ros2_client::QosProfile;
use std::time::Duration;

/// Thrusters of the vehicle (`thrusters/id_0` … `id_5`).
pub const THRUSTERS: usize = 6;

/// Topic names under a namespace.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Topics {
    namespace: String,
}

impl Topics {
    /// Names under `namespace` (`/rexrov2`).
    pub fn new(namespace: &str) -> Topics {
        Topics {
            namespace: namespace.trim_end_matches('/').to_string(),
        }
    }

    fn name(&self, relative: &str) -> String {
        format!("{}/{relative}", self.namespace)
    }

    /// `nav_msgs/Odometry` in: the vehicle state (UUV Simulator's ground truth).
    pub fn pose_gt(&self) -> String {
        self.name("pose_gt")
    }

    /// `uuv_gazebo_ros_plugins_msgs/FloatStamped` out: thruster `i`'s rotor speed command.
    /// Plankton's `id_<i>` (ROS 2 refuses UUV Simulator's `thrusters/<i>/input`).
    pub fn thruster_input(&self, i: usize) -> String {
        self.name(&format!("thrusters/id_{i}/input"))
    }

    /// `geometry_msgs/WrenchStamped` out: B_T f_T in the body frame. Not
    /// `thruster_manager/input_stamped`, which would make UUV Simulator's thruster manager
    /// command the thrusters a second time.
    pub fn wrench(&self) -> String {
        self.name("eompc/wrench")
    }

    /// `std_msgs/Float64MultiArray` out: f_T [N].
    pub fn thrust(&self) -> String {
        self.name("eompc/thrust")
    }

    /// `diagnostic_msgs/DiagnosticArray` out: one status per cycle.
    pub fn diagnostics(&self) -> String {
        self.name("eompc/diagnostics")
    }

    /// `geometry_msgs/TwistWithCovarianceStamped` out: the estimator's world-frame current
    /// (linear part, m/s, with its variances), when the controller has an estimator.
    pub fn current_estimate(&self) -> String {
        self.name("eompc/current_estimate")
    }

    /// `nav_msgs/Odometry` out: the target ζ_d of each cycle.
    pub fn reference(&self) -> String {
        self.name("eompc/reference")
    }

    /// `geometry_msgs/TwistWithCovarianceStamped` in: a known world-frame current (linear
    /// part, m/s) for the controller's model, in place of its estimate.
    pub fn current(&self) -> String {
        self.name("eompc/current")
    }

    /// `nav_msgs/Odometry` in: a target state that replaces the trajectory.
    pub fn target(&self) -> String {
        self.name("eompc/target")
    }

    /// `std_msgs/Empty` in: (re)start the trajectory.
    pub fn start(&self) -> String {
        self.name("eompc/start")
    }
}

/// Reliable, volatile, keep-last 10: the ROS 2 default profile (rmw's
/// `rmw_qos_profile_default`), set explicitly because ros2-client's own defaults differ
/// (best-effort, keep-last 1 for subscriptions). A full send window makes `publish` wait
/// at most 5 ms, so a stuck reader cannot stall the control loop.
pub fn ros2_default_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability(Reliability::Reliable {
            when_full: WhenFull::Wait(Duration::from_millis(5)),
        })
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
}
