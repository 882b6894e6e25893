//! One module per subcommand, each with its `Args` (clap) and a short `run(Args)`; what they
//! share is loading (`load`), writing (`output`) and parsing values (`parse`).

pub mod analyze;
pub mod bench;
pub mod campaign;
pub mod error;
pub mod load;
pub mod metrics;
pub mod node;
pub mod output;
pub mod parse;
pub mod plan;
pub mod reproduce;
pub mod sim_node;
pub mod simulate;
pub mod solve;
pub mod trajectory;

pub use error::CliError;
