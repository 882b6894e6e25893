//! What can be wrong with an estimator.

use std::fmt;

/// An estimator that cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub enum EstimatorError {
    /// A field of `[estimator]` is out of range.
    Config {
        /// The field (`estimator.process.current`).
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The disturbances cannot be told apart from the measured state.
    NotDetectable {
        /// The disturbances asked for.
        disturbances: Vec<String>,
        /// The rank of their effect on the state.
        rank: usize,
    },
    /// B_T is singular, so a disturbance has no equivalent thrust.
    SingularAllocation,
}

impl fmt::Display for EstimatorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EstimatorError::Config { field, message } => write!(f, "{field}: {message}"),
            EstimatorError::NotDetectable { disturbances, rank } => write!(
                f,
                "estimator.bias / estimator.current: the disturbances [{}] are not detectable \
                 from the measured state (their effect on it has rank {rank} < {}, Pannocchia & \
                 Bemporad's condition); estimate fewer, e.g. drop a bias the current already drives",
                disturbances.join(", "),
                disturbances.len()
            ),
            EstimatorError::SingularAllocation => write!(
                f,
                "estimator: the thrust allocation B_T is singular, so a disturbance has no \
                 equivalent thrust for the controller's model"
            ),
        }
    }
}

impl std::error::Error for EstimatorError {}
