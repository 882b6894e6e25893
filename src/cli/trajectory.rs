//! `eompc trajectory`.

use super::CliError;

/// Arguments of `eompc trajectory`.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Run `eompc trajectory`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError("'trajectory' is not built yet".into()))
}
