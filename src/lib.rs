//! The command line's subcommands as a library: the `eompc` binary and the Python binding
//! (`python/`) call the same code, so a run from Python is the CLI's run, errors included.

pub mod cli;
