//! A horizontal half-circle turn: the vehicle reverses its direction of travel.

use super::{arc_points, at_least_one, finite, positive};
use crate::error::PatternError;
use crate::vec3::Vec3;
use std::f64::consts::{FRAC_PI_2, PI};

/// Which way to turn, seen from above.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Turn {
    /// Counter-clockwise.
    Left,
    /// Clockwise.
    Right,
}

/// A half circle of `radius` that starts at `start` travelling along `yaw` and ends travelling
/// the opposite way, 2·radius to the side; z changes linearly by `delta_z`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCircle {
    /// First point, m.
    pub start: Vec3,
    /// Direction of travel at the start, rad.
    pub yaw: f64,
    /// Radius, m.
    pub radius: f64,
    /// Which way to turn.
    pub turn: Turn,
    /// Change of z over the turn, m.
    pub delta_z: f64,
    /// Number of equal steps (≥ 1).
    pub segments: usize,
}

const NAME: &str = "half circle";

impl HalfCircle {
    /// The turn's points, both ends included.
    pub fn points(&self) -> Result<Vec<Vec3>, PatternError> {
        positive(NAME, "radius", self.radius)?;
        at_least_one(NAME, "segments", self.segments)?;
        finite(NAME, &[("yaw", self.yaw), ("delta_z", self.delta_z)])?;
        let side = match self.turn {
            Turn::Left => 1.0,
            Turn::Right => -1.0,
        };
        // The centre lies to the turning side; the start is at angle yaw − side·π/2 from it.
        let to_centre = self.yaw + side * FRAC_PI_2;
        let [x, y, z] = self.start;
        let centre = [
            x + self.radius * to_centre.cos(),
            y + self.radius * to_centre.sin(),
        ];
        let a0 = to_centre + PI;
        Ok(arc_points(
            centre,
            self.radius,
            (a0, a0 + side * PI),
            (z, z + self.delta_z),
            self.segments,
        ))
    }
}
