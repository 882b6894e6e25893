//! The closed loop: a policy at its control rate against the plant at its fine step, the
//! reference from the scenario, zero-order hold of each command, an optional computation
//! delay (Algorithm 7). One runner for every policy, one log, metrics as a function of it.

mod log;
mod log_csv;
mod metrics;
mod path_metrics;
mod policy;
mod runner;

pub use log::{angle_difference, error_norms, EndState, Log, LogRow};
pub(crate) use log_csv::write_atomically;
pub use log_csv::{columns, failure_action_name, status_name, LogError, LOG_FILE, RUN_FILE};
pub use metrics::{mean_absolute_error, quantile, Metrics};
pub use path_metrics::PathMetrics;
pub use policy::{Decision, Delay, Policy};
pub use runner::{run, RunError, World, MAX_STEPS};
