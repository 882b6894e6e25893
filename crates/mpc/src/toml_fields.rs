//! TOML into typed configurations with errors that say where: the line of the text (from the
//! parser's span) and the dotted path of the field (`horizon.prediction`, via
//! `serde_path_to_error`), so that a wrong type names the field, not only what was expected.
//! The controller's, the scenario's and the campaign's files read through here.

use core::fmt;

use serde::de::DeserializeOwned;

/// Why a TOML document is not the configuration asked for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TomlError {
    /// The line (from 1) where the parser or the field's value failed, when known.
    pub line: Option<usize>,
    /// The dotted path of the field, when the document parsed but a value did not fit.
    pub field: Option<String>,
    /// What is wrong (the first line of the parser's message).
    pub message: String,
}

impl fmt::Display for TomlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(line) = self.line {
            write!(f, "line {line}: ")?;
        }
        if let Some(field) = &self.field {
            write!(f, "`{field}`: ")?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for TomlError {}

impl TomlError {
    /// The message with its line (`line 3: duplicate key`), for errors that show the field
    /// apart.
    pub fn message_at_line(&self) -> String {
        match self.line {
            Some(line) => format!("line {line}: {}", self.message),
            None => self.message.clone(),
        }
    }
}

fn line_of(text: &str, error: &toml::de::Error) -> Option<usize> {
    let start = error.span()?.start.min(text.len());
    Some(text[..start].matches('\n').count() + 1)
}

fn message(error: &toml::de::Error) -> String {
    error
        .message()
        .lines()
        .next()
        .unwrap_or("invalid TOML")
        .to_string()
}

/// The field path of a `serde_path_to_error` error, none for the document itself.
fn field(path: &serde_path_to_error::Path) -> Option<String> {
    let text = path.to_string();
    (text != "." && !text.is_empty()).then_some(text)
}

/// Parse `text` as a `T`.
pub fn from_str<T: DeserializeOwned>(text: &str) -> Result<T, TomlError> {
    let syntax = |e: toml::de::Error| TomlError {
        line: line_of(text, &e),
        field: None,
        message: message(&e),
    };
    let de = toml::Deserializer::parse(text).map_err(syntax)?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let field = field(e.path());
        let inner = e.into_inner();
        TomlError {
            line: line_of(text, &inner),
            field,
            message: message(&inner),
        }
    })
}

/// A parsed document as a `T` (no text, so no line: the field path says where).
pub fn from_value<T: DeserializeOwned>(value: toml::Value) -> Result<T, TomlError> {
    serde_path_to_error::deserialize(value).map_err(|e| TomlError {
        line: None,
        field: field(e.path()),
        message: message(e.inner()),
    })
}
