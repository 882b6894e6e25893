//! Errors as Python exceptions: `eompc.Error`, a `ValueError`, whose message is the line the
//! CLI prints after `eompc: error:` (it names the file, the field or the value).

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

use eompc_cli::cli::CliError;

create_exception!(
    eompc,
    Error,
    PyValueError,
    "An input eompc refuses or a run that cannot go on; the message is the CLI's."
);

/// The CLI's error as `eompc.Error` with its one-line message.
pub fn cli(err: CliError) -> PyErr {
    Error::new_err(err.to_string())
}

/// Any displayable error as `eompc.Error`, kept to one line as the CLI does.
pub fn message(err: impl std::fmt::Display) -> PyErr {
    cli(CliError(err.to_string()))
}
