//! A vertical lawn-mower on the net wall: passes up and down the wall at a standoff radius,
//! each pass drifting along the wall, optionally joined by level steps along it.

use super::{arc_points, at_least_one, finite, positive};
use crate::error::PatternError;
use crate::vec3::Vec3;

/// `passes` alternate downward and upward passes between `z_top` and `z_bottom` on the circle
/// of `radius`. Each pass sweeps `pass_sweep` rad along the wall (0 = vertical), each level
/// step between passes `step_sweep` rad (0 = a sawtooth); negative sweeps run clockwise.
///
/// Vertical passes keep the yaw of the motion before them (plant-notes §2.4), so on a curved
/// wall the yaw jumps by the step's change of direction when the next level step begins; a
/// non-zero `pass_sweep` keeps the yaw continuous.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawnMower {
    /// World (x, y) of the pen axis, m.
    pub centre: [f64; 2],
    /// Radius of the circle the passes lie on, m.
    pub radius: f64,
    /// Angle of the first point, rad, CCW from +x.
    pub start_angle: f64,
    /// Angle swept along the wall during each pass, rad.
    pub pass_sweep: f64,
    /// Angle swept by each level step between passes, rad.
    pub step_sweep: f64,
    /// Number of passes (≥ 1).
    pub passes: usize,
    /// Top of the passes, m.
    pub z_top: f64,
    /// Bottom of the passes, m (below `z_top`).
    pub z_bottom: f64,
    /// True to start at the top going down.
    pub start_down: bool,
    /// Number of equal steps along each pass (≥ 1).
    pub segments_per_pass: usize,
}

const NAME: &str = "lawn-mower";

impl LawnMower {
    /// The pattern's points, both ends included.
    pub fn points(&self) -> Result<Vec<Vec3>, PatternError> {
        positive(NAME, "radius", self.radius)?;
        positive(NAME, "z_top - z_bottom", self.z_top - self.z_bottom)?;
        at_least_one(NAME, "passes", self.passes)?;
        at_least_one(NAME, "segments_per_pass", self.segments_per_pass)?;
        finite(
            NAME,
            &[
                ("start_angle", self.start_angle),
                ("pass_sweep", self.pass_sweep),
                ("step_sweep", self.step_sweep),
            ],
        )?;
        if self.pass_sweep == 0.0 && self.step_sweep == 0.0 && self.passes > 1 {
            return Err(PatternError {
                pattern: NAME,
                message:
                    "`pass_sweep` and `step_sweep` are both 0, so the passes retrace each other"
                        .into(),
            });
        }
        let mut angle = self.start_angle;
        let mut down = self.start_down;
        let mut points: Vec<Vec3> = vec![];
        for pass in 0..self.passes {
            let (z0, z1) = if down {
                (self.z_top, self.z_bottom)
            } else {
                (self.z_bottom, self.z_top)
            };
            if pass > 0 && self.step_sweep != 0.0 {
                angle += self.step_sweep;
            }
            let sweep = (angle, angle + self.pass_sweep);
            let pass_points = arc_points(
                self.centre,
                self.radius,
                sweep,
                (z0, z1),
                self.segments_per_pass,
            );
            let skip = usize::from(pass > 0 && self.step_sweep == 0.0);
            points.extend(pass_points.into_iter().skip(skip));
            angle += self.pass_sweep;
            down = !down;
        }
        Ok(points)
    }
}
