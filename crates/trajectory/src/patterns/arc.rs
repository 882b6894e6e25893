//! An arc around the pen at a standoff radius, with a depth profile of steps and slopes.

use super::{arc_points, at_least_one, finite, positive};
use crate::error::PatternError;
use crate::vec3::Vec3;
use std::cmp::Ordering;

/// One corner of a depth profile: depth `z` (m, negative down) at `at` ∈ [0, 1] of the arc.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DepthKnot {
    /// Fraction of the arc's sweep.
    pub at: f64,
    /// Depth there, m.
    pub z: f64,
}

/// An arc about the pen axis whose depth follows a piecewise-linear profile over the sweep:
/// knots close together make a depth step, knots far apart a slope.
#[derive(Debug, Clone, PartialEq)]
pub struct PenArc {
    /// World (x, y) of the pen axis, m.
    pub centre: [f64; 2],
    /// Radius of the arc (pen radius + standoff), m.
    pub radius: f64,
    /// Start angle, rad, CCW from +x.
    pub start_angle: f64,
    /// End angle, rad; below `start_angle` the arc runs clockwise.
    pub end_angle: f64,
    /// Depth profile, `at` strictly increasing from 0 to 1.
    pub depth: Vec<DepthKnot>,
    /// Number of equal steps along each piece of the profile (≥ 1).
    pub segments_per_piece: Vec<usize>,
}

const NAME: &str = "pen arc";

impl PenArc {
    /// The arc's points, both ends included, with a waypoint at every depth knot.
    pub fn points(&self) -> Result<Vec<Vec3>, PatternError> {
        positive(NAME, "radius", self.radius)?;
        finite(
            NAME,
            &[
                ("start_angle", self.start_angle),
                ("end_angle", self.end_angle),
                ("centre.x", self.centre[0]),
                ("centre.y", self.centre[1]),
            ],
        )?;
        let knots = &self.depth;
        let fail = |message: String| {
            Err(PatternError {
                pattern: NAME,
                message,
            })
        };
        if knots.len() < 2 || knots[0].at != 0.0 || knots[knots.len() - 1].at != 1.0 {
            return fail("`depth` needs knots at 0 and at 1".into());
        }
        if knots
            .windows(2)
            .any(|w| w[0].at.partial_cmp(&w[1].at) != Some(Ordering::Less))
            || knots.iter().any(|k| !k.z.is_finite())
        {
            return fail("`depth` knots must have finite z and strictly increasing `at`".into());
        }
        if self.segments_per_piece.len() != knots.len() - 1 {
            return fail(format!(
                "`segments_per_piece` needs one count per piece ({}), got {}",
                knots.len() - 1,
                self.segments_per_piece.len()
            ));
        }
        let sweep = self.end_angle - self.start_angle;
        let mut points = vec![];
        for (w, &n) in knots.windows(2).zip(&self.segments_per_piece) {
            at_least_one(NAME, "segments_per_piece", n)?;
            let angles = (
                self.start_angle + w[0].at * sweep,
                self.start_angle + w[1].at * sweep,
            );
            let piece = arc_points(self.centre, self.radius, angles, (w[0].z, w[1].z), n);
            let skip = usize::from(!points.is_empty());
            points.extend(piece.into_iter().skip(skip));
        }
        Ok(points)
    }
}
