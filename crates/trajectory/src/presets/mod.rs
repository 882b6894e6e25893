//! Named presets: a waypoint file shipped with the code (embedded), the generator that
//! produced it, and the options it is meant to be flown with.

mod blue_endeavour;

use crate::error::{TrajectoryError, WaypointError};
use crate::options::TrajectoryOptions;
use crate::reference_trajectory::Trajectory;
use crate::vec3::Vec3;
use crate::waypoint::WaypointSet;
use crate::waypoint_file::FileFormat;
use std::fmt;

pub use blue_endeavour::BLUE_ENDEAVOUR;

/// A named waypoint set with its options.
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// Name used on the command line, e.g. `blue-endeavour`.
    pub name: &'static str,
    /// A title for figures.
    pub title: &'static str,
    /// One line saying what it is (and whose it is).
    pub description: &'static str,
    /// Path of the shipped waypoint file, relative to the workspace root.
    pub file: &'static str,
    /// The shipped waypoint file's text, embedded at build time.
    pub text: &'static str,
    /// Options it is flown with by default.
    pub options: TrajectoryOptions,
    /// The generator the shipped file was written from (text of the whole file).
    pub generate: fn() -> Result<String, PresetError>,
    /// Places on the route worth pointing at in a figure.
    pub landmarks: fn() -> Vec<Landmark>,
}

/// A named place on a route (for figures).
#[derive(Debug, Clone, PartialEq)]
pub struct Landmark {
    /// What happens there, e.g. "half-circle turn".
    pub label: String,
    /// Where, m.
    pub at: Vec3,
}

/// All presets.
pub const PRESETS: &[Preset] = &[BLUE_ENDEAVOUR];

/// A preset that cannot be found or built.
#[derive(Debug, Clone, PartialEq)]
pub enum PresetError {
    /// No preset has this name.
    Unknown {
        /// The name asked for.
        name: String,
    },
    /// The generator's parameters are wrong.
    Pattern(crate::error::PatternError),
    /// The waypoints are wrong.
    Waypoints(WaypointError),
    /// The trajectory cannot be built.
    Trajectory(TrajectoryError),
}

impl fmt::Display for PresetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PresetError::Unknown { name } => {
                let known: Vec<&str> = PRESETS.iter().map(|p| p.name).collect();
                write!(f, "unknown preset `{name}` (known: {})", known.join(", "))
            }
            PresetError::Pattern(e) => e.fmt(f),
            PresetError::Waypoints(e) => e.fmt(f),
            PresetError::Trajectory(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PresetError {}

impl From<crate::error::PatternError> for PresetError {
    fn from(e: crate::error::PatternError) -> Self {
        PresetError::Pattern(e)
    }
}

impl From<WaypointError> for PresetError {
    fn from(e: WaypointError) -> Self {
        PresetError::Waypoints(e)
    }
}

/// The preset called `name`.
pub fn preset(name: &str) -> Result<&'static Preset, PresetError> {
    PRESETS
        .iter()
        .find(|p| p.name == name)
        .ok_or_else(|| PresetError::Unknown { name: name.into() })
}

impl Preset {
    /// The waypoints of the shipped (embedded) file.
    pub fn waypoints(&self) -> Result<WaypointSet, PresetError> {
        Ok(WaypointSet::parse(self.text, FileFormat::Yaml, self.file)?)
    }

    /// The trajectory with the preset's own options.
    pub fn trajectory(&self) -> Result<Trajectory, PresetError> {
        self.trajectory_with(&self.options)
    }

    /// The trajectory with other options.
    pub fn trajectory_with(&self, options: &TrajectoryOptions) -> Result<Trajectory, PresetError> {
        Trajectory::new(&self.waypoints()?, options).map_err(PresetError::Trajectory)
    }
}
