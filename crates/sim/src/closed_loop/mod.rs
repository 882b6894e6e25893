//! The closed loop: a controller at R_c against the plant at its fine step, the reference from a
//! trajectory, zero-order hold of each command, an optional computation delay (Algorithm 7).

mod log;
mod metrics;
mod runner;

pub use log::{write_csv, write_mcap, LogRow};
pub use metrics::{angle_difference, compute_metrics, mean_absolute_error, Metrics};
pub use runner::{run, Delay, Policy, RunError, RunOutput, Scenario};
