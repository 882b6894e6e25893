//! `eompc simulate`.

use super::CliError;

/// Arguments of `eompc simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `eompc simulate`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError("'simulate' is not built yet".into()))
}
