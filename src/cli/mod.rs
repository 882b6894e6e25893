//! One module per subcommand. Each exposes `Args` (clap) and `run(Args) -> Result<(), CliError>`.

pub mod error;
pub mod simulate;
pub mod trajectory;

pub use error::CliError;
