//! Reference trajectories for the net-pen inspection: waypoint sets (UUV Simulator's YAML, or
//! TOML), the LIPB interpolator as UUV Simulator builds it (lines + quintic Bézier blends, path
//! parameter linear in time) or an arc-length time law with a bounded speed, the full 12-state
//! reference ζ_d(t), net-pen pattern generators and the Blue Endeavour preset.
//!
//! Pure Rust, independent of the vehicle crates: the simulator, the MPC runner and the ROS 2
//! node all read references from here.

#![deny(missing_docs)]

pub mod arc_length;
pub mod blend;
pub mod clock;
pub mod error;
pub mod geometry;
pub mod heading;
pub mod options;
pub mod path;
pub mod patterns;
pub mod presets;
pub mod reference;
pub mod reference_trajectory;
pub mod segment;
pub mod site;
pub mod spline;
pub mod summary;
pub mod vec3;
pub mod waypoint;
pub mod waypoint_file;

pub use error::{PatternError, SiteError, TrajectoryError, WaypointError, WaypointProblem};
pub use geometry::{Bend, GeometryError, PathGeometry, PathSample};
pub use options::{TimeLaw, TrajectoryOptions};
pub use path::{Path, PathPoint};
pub use presets::{preset, Preset, PresetError, PRESETS};
pub use reference::Reference;
pub use reference_trajectory::Trajectory;
pub use site::{NetPen, Site};
pub use summary::Summary;
pub use waypoint::{Frame, Waypoint, WaypointSet};
pub use waypoint_file::FileFormat;
