//! The error every subcommand returns: one line a user can act on; `main` exits with status 2.

use std::fmt;

/// A user-facing error: printed as one line, exit status 2.
#[derive(Debug)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Keep it to one line whatever the source error printed.
        let one_line: String = self.0.split_whitespace().collect::<Vec<_>>().join(" ");
        f.write_str(&one_line)
    }
}

impl std::error::Error for CliError {}

impl CliError {
    /// Wrap any displayable error with a context prefix, e.g. the file it concerns.
    pub fn context(context: impl fmt::Display, err: impl fmt::Display) -> Self {
        CliError(format!("{context}: {err}"))
    }
}
