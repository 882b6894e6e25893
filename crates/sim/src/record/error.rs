//! Why a recording failed.

use std::path::PathBuf;

/// A failure of the MCAP recorder. After any failure the partial file is removed.
#[derive(Debug)]
pub enum RecordError {
    /// The file could not be created, written or renamed.
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        reason: String,
    },
    /// The MCAP writer refused.
    Mcap {
        /// The file.
        path: PathBuf,
        /// The writer's message.
        reason: String,
    },
    /// A time that is negative or not finite.
    BadTime {
        /// The time given [s].
        t: f64,
    },
    /// The recorder was finished, or failed earlier.
    Closed,
}

impl core::fmt::Display for RecordError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            RecordError::Io { path, reason } => write!(f, "{}: {reason}", path.display()),
            RecordError::Mcap { path, reason } => write!(f, "{}: MCAP: {reason}", path.display()),
            RecordError::BadTime { t } => {
                write!(f, "record time {t} s is not a finite, non-negative number")
            }
            RecordError::Closed => f.write_str("the MCAP recorder is already finished or failed"),
        }
    }
}

impl std::error::Error for RecordError {}
