//! A helix about a vertical axis (UUV Simulator `waypoint_set.generate_helix`, with the end
//! point included so that patterns chain).

use super::{arc_points, at_least_one, finite, positive};
use crate::error::PatternError;
use crate::vec3::Vec3;
use std::f64::consts::TAU;

/// `turns` turns (negative: clockwise) of radius `radius` about `centre`, z changing by `delta_z`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helix {
    /// Centre of the first turn [x, y, z], m.
    pub centre: Vec3,
    /// Radius, m.
    pub radius: f64,
    /// Angle of the first point, rad, CCW from +x.
    pub start_angle: f64,
    /// Number of turns; negative runs clockwise.
    pub turns: f64,
    /// Change of z over the whole helix, m.
    pub delta_z: f64,
    /// Number of equal steps (≥ 1).
    pub segments: usize,
}

const NAME: &str = "helix";

impl Helix {
    /// The helix's points, both ends included.
    pub fn points(&self) -> Result<Vec<Vec3>, PatternError> {
        positive(NAME, "radius", self.radius)?;
        at_least_one(NAME, "segments", self.segments)?;
        finite(
            NAME,
            &[
                ("turns", self.turns),
                ("delta_z", self.delta_z),
                ("start_angle", self.start_angle),
                ("centre.z", self.centre[2]),
            ],
        )?;
        let [cx, cy, cz] = self.centre;
        Ok(arc_points(
            [cx, cy],
            self.radius,
            (self.start_angle, self.start_angle + TAU * self.turns),
            (cz, cz + self.delta_z),
            self.segments,
        ))
    }
}
