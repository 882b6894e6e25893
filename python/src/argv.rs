//! Keyword arguments as the CLI's flags: `simulate(...)` and `plan(...)` build the argument
//! vector of `eompc simulate` / `eompc plan` and parse it with the CLI's own parser, so every
//! value is checked, and refused, exactly as on the command line.

use clap::Parser;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{number, overrides};
use crate::error;

/// An argument vector under construction.
pub struct Argv(Vec<String>);

impl Argv {
    /// `eompc <subcommand>`.
    pub fn new(subcommand: &str) -> Self {
        Argv(vec![subcommand.to_string()])
    }

    /// `--flag` when `on`.
    pub fn switch(&mut self, flag: &str, on: bool) {
        if on {
            self.0.push(format!("--{flag}"));
        }
    }

    /// `--flag=text` when given.
    pub fn text(&mut self, flag: &str, value: Option<String>) {
        if let Some(v) = value {
            self.0.push(format!("--{flag}={v}"));
        }
    }

    /// `--flag=x` with x printed to parse back to the same bits.
    pub fn number(&mut self, flag: &str, value: Option<f64>) {
        self.text(flag, value.map(number));
    }

    /// `--flag=path`.
    pub fn path(&mut self, flag: &str, value: Option<std::path::PathBuf>) {
        self.text(flag, value.map(|p| p.display().to_string()));
    }

    /// `--set key=value` for each override.
    pub fn overrides(&mut self, dict: Option<&Bound<'_, PyDict>>) -> PyResult<()> {
        for o in overrides(dict)? {
            self.0.push(format!("--set={o}"));
        }
        Ok(())
    }

    /// Parse with the CLI's parser; a refusal is the first line of the CLI's message.
    pub fn parse<P: Parser>(self) -> PyResult<P> {
        P::try_parse_from(self.0).map_err(|e| {
            let text = e.to_string();
            let first = text.lines().next().unwrap_or_default();
            error::message(first.strip_prefix("error: ").unwrap_or(first))
        })
    }
}
