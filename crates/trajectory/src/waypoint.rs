//! Waypoints and waypoint sets as UUV Simulator defines them (`uuv_waypoints`).

use crate::error::{WaypointError, WaypointProblem};
use crate::vec3::Vec3;

/// How errors name a set built in code rather than read from a file.
pub const SET_SOURCE: &str = "waypoint set";

/// The frame the waypoints are given in (`inertial_frame_id`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Frame {
    /// `world`: east-north-up, z up (our frame).
    #[default]
    World,
    /// `world_ned`: north-east-down; `world` rotated by π about x, so (x, y, z) ↦ (x, −y, −z).
    WorldNed,
}

impl Frame {
    /// The name used in waypoint files.
    pub fn name(self) -> &'static str {
        match self {
            Frame::World => "world",
            Frame::WorldNed => "world_ned",
        }
    }

    /// Parse a frame name as written in waypoint files.
    pub fn from_name(name: &str) -> Option<Frame> {
        match name {
            "world" => Some(Frame::World),
            "world_ned" => Some(Frame::WorldNed),
            _ => None,
        }
    }
}

/// One waypoint: where to pass, how fast at most, and a heading offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint {
    /// Position [x, y, z] in metres, in the set's frame.
    pub point: Vec3,
    /// Maximum forward speed on the way to this waypoint, m/s (> 0).
    pub max_forward_speed: f64,
    /// Heading offset added to the path-tangent yaw, rad (UUV Simulator's `heading`).
    pub heading: f64,
    /// Stored as UUV Simulator does; the LIPB interpolator never reads it.
    pub use_fixed_heading: bool,
}

impl Waypoint {
    /// A waypoint with zero heading offset.
    pub fn new(point: Vec3, max_forward_speed: f64) -> Self {
        Waypoint {
            point,
            max_forward_speed,
            heading: 0.0,
            use_fixed_heading: false,
        }
    }

    /// Check the values: finite point and heading, positive finite speed.
    /// `index` and `source` only label the error.
    pub fn validate(&self, source: &str, index: usize) -> Result<(), WaypointError> {
        let field =
            |field: &str, message: String| WaypointError::field(source, index, field, message);
        if let Some(bad) = self.point.iter().find(|c| !c.is_finite()) {
            return Err(field(
                "point",
                format!("coordinates must be finite, got {bad}"),
            ));
        }
        if !(self.max_forward_speed.is_finite() && self.max_forward_speed > 0.0) {
            return Err(field(
                "max_forward_speed",
                format!(
                    "must be a positive number of m/s, got {}",
                    self.max_forward_speed
                ),
            ));
        }
        if !self.heading.is_finite() {
            return Err(field(
                "heading",
                format!("must be a finite angle in rad, got {}", self.heading),
            ));
        }
        Ok(())
    }
}

/// An ordered list of waypoints in one frame; no point repeats the one before it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WaypointSet {
    frame: Frame,
    waypoints: Vec<Waypoint>,
}

impl WaypointSet {
    /// An empty set in `frame`.
    pub fn new(frame: Frame) -> Self {
        WaypointSet {
            frame,
            waypoints: Vec::new(),
        }
    }

    /// A `world`-frame set from points, all with the same maximum forward speed.
    pub fn from_points(points: &[Vec3], max_forward_speed: f64) -> Result<Self, WaypointError> {
        let mut set = WaypointSet::new(Frame::World);
        for &p in points {
            set.push(Waypoint::new(p, max_forward_speed))?;
        }
        Ok(set)
    }

    /// Append a waypoint after validating it; a point equal to the last one is rejected
    /// ("Cannot add repeated waypoint" in UUV Simulator).
    pub fn push(&mut self, waypoint: Waypoint) -> Result<(), WaypointError> {
        let index = self.waypoints.len();
        waypoint.validate(SET_SOURCE, index)?;
        if self.waypoints.last().map(|w| w.point) == Some(waypoint.point) {
            return Err(WaypointError::new(
                SET_SOURCE,
                WaypointProblem::Repeated {
                    index,
                    point: waypoint.point,
                },
            ));
        }
        self.waypoints.push(waypoint);
        Ok(())
    }

    /// The frame the points are expressed in.
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// The waypoints in order.
    pub fn waypoints(&self) -> &[Waypoint] {
        &self.waypoints
    }

    /// Number of waypoints.
    pub fn len(&self) -> usize {
        self.waypoints.len()
    }

    /// True when there is no waypoint.
    pub fn is_empty(&self) -> bool {
        self.waypoints.is_empty()
    }

    /// The points alone.
    pub fn points(&self) -> Vec<Vec3> {
        self.waypoints.iter().map(|w| w.point).collect()
    }

    /// The same set expressed in `world` (ENU, z up): `world_ned` points become (x, −y, −z)
    /// and heading offsets change sign.
    pub fn to_world(&self) -> WaypointSet {
        match self.frame {
            Frame::World => self.clone(),
            Frame::WorldNed => WaypointSet {
                frame: Frame::World,
                waypoints: self
                    .waypoints
                    .iter()
                    .map(|w| Waypoint {
                        point: [w.point[0], -w.point[1], -w.point[2]],
                        heading: -w.heading,
                        ..*w
                    })
                    .collect(),
            },
        }
    }
}
