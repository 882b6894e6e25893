//! Errors: what went wrong, in which file, at which waypoint and field.

use crate::vec3::Vec3;
use std::fmt;

/// A waypoint file or waypoint set that cannot be used, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct WaypointError {
    /// The file concerned ("waypoint set" for sets built in code).
    pub file: String,
    /// What is wrong.
    pub problem: WaypointProblem,
}

/// What is wrong with a waypoint file or set.
#[derive(Debug, Clone, PartialEq)]
pub enum WaypointProblem {
    /// The file could not be read (the operating system's message).
    Read(String),
    /// The file's extension is neither `.yaml`/`.yml` nor `.toml`.
    Format,
    /// The file is not valid YAML or TOML (the parser's message).
    Syntax(String),
    /// The top level is neither a list of waypoints nor a map with `waypoints`.
    Layout(String),
    /// One field of one waypoint is missing or has a bad value.
    Field {
        /// Index of the waypoint, counting from 0.
        index: usize,
        /// Name of the field, as written in the file.
        field: String,
        /// What is wrong, with the value found.
        message: String,
    },
    /// A waypoint has the same point as the one before it.
    Repeated {
        /// Index of the repeated waypoint, counting from 0.
        index: usize,
        /// The repeated point.
        point: Vec3,
    },
}

impl WaypointError {
    /// An error about `file`.
    pub fn new(file: &str, problem: WaypointProblem) -> Self {
        WaypointError {
            file: file.to_string(),
            problem,
        }
    }

    /// A bad field of waypoint `index` in `file`.
    pub fn field(file: &str, index: usize, field: &str, message: String) -> Self {
        WaypointError::new(
            file,
            WaypointProblem::Field {
                index,
                field: field.to_string(),
                message,
            },
        )
    }
}

impl fmt::Display for WaypointError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.file, self.problem)
    }
}

impl fmt::Display for WaypointProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WaypointProblem::Read(message) => write!(f, "cannot read: {message}"),
            WaypointProblem::Format => {
                f.write_str("unknown waypoint file format (use .yaml, .yml or .toml)")
            }
            WaypointProblem::Syntax(message) => write!(f, "not valid: {message}"),
            WaypointProblem::Layout(message) => f.write_str(message),
            WaypointProblem::Field {
                index,
                field,
                message,
            } => write!(f, "waypoints[{index}].{field}: {message}"),
            WaypointProblem::Repeated { index, point } => write!(
                f,
                "waypoints[{index}].point: {point:?} repeats the previous waypoint"
            ),
        }
    }
}

impl std::error::Error for WaypointError {}

/// A trajectory that cannot be built from the given waypoints and options.
#[derive(Debug, Clone, PartialEq)]
pub enum TrajectoryError {
    /// LIPB needs at least two waypoints.
    TooFewWaypoints {
        /// How many were given.
        count: usize,
    },
    /// The path turns back on itself exactly at a waypoint, so no blend can join the lines.
    Reversal {
        /// Index of the waypoint where the path reverses, counting from 0.
        index: usize,
    },
    /// An option has a value out of its range.
    Option {
        /// Name of the option.
        name: &'static str,
        /// What is wrong, with the value found.
        message: String,
    },
}

impl fmt::Display for TrajectoryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrajectoryError::TooFewWaypoints { count } => {
                write!(f, "a trajectory needs at least 2 waypoints, got {count}")
            }
            TrajectoryError::Reversal { index } => write!(
                f,
                "waypoints[{index}]: the path turns back on itself by exactly 180°, \
                 so no blend can join the two lines"
            ),
            TrajectoryError::Option { name, message } => write!(f, "option `{name}`: {message}"),
        }
    }
}

impl std::error::Error for TrajectoryError {}

/// A pattern generator given parameters it cannot draw.
#[derive(Debug, Clone, PartialEq)]
pub struct PatternError {
    /// The pattern, e.g. "lawn-mower".
    pub pattern: &'static str,
    /// What is wrong, with the value found.
    pub message: String,
}

impl fmt::Display for PatternError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} pattern: {}", self.pattern, self.message)
    }
}

impl std::error::Error for PatternError {}

/// A site file that cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub struct SiteError {
    /// The file concerned.
    pub file: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SiteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.file, self.message)
    }
}

impl std::error::Error for SiteError {}

/// A TOML parse error in one line: the line number and text where it is, then the message.
pub(crate) fn describe_toml_error(text: &str, error: &toml::de::Error) -> String {
    let message = error.message();
    let Some(span) = error.span() else {
        return message.to_string();
    };
    let start = span.start.min(text.len());
    let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let line_number = text[..line_start].matches('\n').count() + 1;
    let line = text[line_start..line_end].trim();
    format!("line {line_number} (`{line}`): {message}")
}
