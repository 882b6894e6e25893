//! A close look at a patch of net: leave the standoff arc straight toward the net, follow the
//! net at a closer range, and back out. Its four corners are sharp right-angle turns.

use super::{arc_points, at_least_one, finite, positive};
use crate::error::PatternError;
use crate::vec3::Vec3;

/// Starting on the circle of `radius` at `start_angle`, go radially in by `approach`, sweep
/// `sweep` rad along the closer circle (negative: clockwise), and return radially to `radius`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NetApproach {
    /// World (x, y) of the pen axis, m.
    pub centre: [f64; 2],
    /// Radius of the standoff circle the pattern starts and ends on, m.
    pub radius: f64,
    /// Angle of the first point, rad, CCW from +x.
    pub start_angle: f64,
    /// Radial distance moved toward the net, m (less than `radius`).
    pub approach: f64,
    /// Angle swept along the closer circle, rad.
    pub sweep: f64,
    /// Depth of the whole pattern, m.
    pub z: f64,
    /// Number of equal steps along the closer circle (≥ 1).
    pub segments: usize,
}

const NAME: &str = "net approach";

impl NetApproach {
    /// The pattern's points, both ends included.
    pub fn points(&self) -> Result<Vec<Vec3>, PatternError> {
        positive(NAME, "approach", self.approach)?;
        positive(NAME, "radius - approach", self.radius - self.approach)?;
        at_least_one(NAME, "segments", self.segments)?;
        finite(
            NAME,
            &[
                ("start_angle", self.start_angle),
                ("sweep", self.sweep),
                ("z", self.z),
            ],
        )?;
        let (a0, a1) = (self.start_angle, self.start_angle + self.sweep);
        let on = |r: f64, a: f64| {
            [
                self.centre[0] + r * a.cos(),
                self.centre[1] + r * a.sin(),
                self.z,
            ]
        };
        let inner = self.radius - self.approach;
        let mut points = vec![on(self.radius, a0)];
        points.extend(arc_points(
            self.centre,
            inner,
            (a0, a1),
            (self.z, self.z),
            self.segments,
        ));
        points.push(on(self.radius, a1));
        Ok(points)
    }
}
