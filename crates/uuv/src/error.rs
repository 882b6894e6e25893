//! Errors of the vehicle crate: readable, naming the file and the field.

use core::fmt;

/// Why a set of vehicle parameters could not be loaded.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamsError {
    /// The file could not be read.
    Read {
        /// The file.
        path: String,
        /// The operating system's reason.
        message: String,
    },
    /// Not valid TOML, a missing or unknown key, or a value of the wrong type.
    Parse {
        /// The file (or other source) it came from.
        source: String,
        /// The parser's message (names the key and the line).
        message: String,
    },
    /// A value that parsed but makes no physical sense.
    Invalid {
        /// The file (or other source) it came from.
        source: String,
        /// The dotted path of the field, e.g. `rigid_body.mass`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
}

impl fmt::Display for ParamsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamsError::Read { path, message } => write!(f, "cannot read {path}: {message}"),
            ParamsError::Parse { source, message } => {
                write!(f, "{source}: {}", message.trim_end())
            }
            ParamsError::Invalid {
                source,
                field,
                reason,
            } => write!(f, "{source}: field `{field}`: {reason}"),
        }
    }
}

impl std::error::Error for ParamsError {}

/// A field-level problem before the source is known.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FieldError {
    pub field: String,
    pub reason: String,
}

impl FieldError {
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> Self {
        FieldError {
            field: field.into(),
            reason: reason.into(),
        }
    }

    pub fn in_source(self, source: &str) -> ParamsError {
        ParamsError::Invalid {
            source: source.to_string(),
            field: self.field,
            reason: self.reason,
        }
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "field `{}`: {}", self.field, self.reason)
    }
}
