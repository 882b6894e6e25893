//! Why a recording failed.

use std::path::PathBuf;

/// A failure of the bag recorder. What was written stays in the `.partial` folder.
#[derive(Debug)]
pub enum RecordError {
    /// A file or folder could not be created, written or renamed.
    Io {
        /// The file or folder.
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
    /// The bag's path holds something that is not a bag, which it will not replace.
    NotABag {
        /// The path.
        path: PathBuf,
        /// What is there.
        reason: String,
    },
    /// A time that is negative or not finite.
    BadTime {
        /// The time given [s].
        t: f64,
    },
    /// A start time header stamps cannot hold.
    BadStartTime {
        /// The start time [ns since the epoch].
        ns: u64,
    },
    /// The recorder was finished, or failed earlier.
    Closed,
}

impl core::fmt::Display for RecordError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            RecordError::Io { path, reason } => write!(f, "{}: {reason}", path.display()),
            RecordError::Mcap { path, reason } => write!(f, "{}: MCAP: {reason}", path.display()),
            RecordError::NotABag { path, reason } => write!(f, "{}: {reason}", path.display()),
            RecordError::BadTime { t } => {
                write!(f, "record time {t} s is not a finite, non-negative number")
            }
            RecordError::BadStartTime { ns } => write!(
                f,
                "start time {ns} ns is after 2038-01-18, which ROS 2 header stamps cannot hold"
            ),
            RecordError::Closed => f.write_str("the MCAP recorder is already finished or failed"),
        }
    }
}

impl std::error::Error for RecordError {}
