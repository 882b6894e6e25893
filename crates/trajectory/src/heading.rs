//! Yaw along an LIPB path (plant-notes §2.4; `lipb_interpolator.generate_quat`):
//! the yaw of the displacement over the last time step, kept when that displacement is
//! vertical, plus a heading offset splined over the knots. The result is unwrapped (no 2π
//! jumps) so that controllers can take plain yaw differences.

use crate::path::{Path, PathPoint};
use crate::spline::CubicSpline;
use crate::vec3::{horizontal_norm, norm, Vec3};
use crate::waypoint::WaypointSet;
use std::f64::consts::{PI, TAU};

/// A displacement whose horizontal part is below this fraction of its length is vertical.
const VERTICAL: f64 = 1e-9;

/// Per-segment unwrapped reference yaws and the heading-offset spline.
#[derive(Debug, Clone, PartialEq)]
pub struct Heading {
    /// Unwrapped yaw that each segment's yaw is kept within π of (the line's own yaw, a blend's
    /// mid-point yaw, or the yaw held through vertical motion).
    reference: Vec<f64>,
    /// Heading offset as a function of the LIPB parameter s; `None` when all offsets are zero.
    offset: Option<Offset>,
}

#[derive(Debug, Clone, PartialEq)]
enum Offset {
    Constant(f64),
    Spline(CubicSpline),
}

/// The yaw of a horizontal direction, or `None` when the direction is (nearly) vertical.
fn direction_yaw(d: Vec3) -> Option<f64> {
    let n = norm(d);
    (n > 0.0 && horizontal_norm(d) > VERTICAL * n).then(|| d[1].atan2(d[0]))
}

/// The angle equal to `angle` modulo 2π nearest to `near`.
pub fn unwrap_near(angle: f64, near: f64) -> f64 {
    angle + TAU * ((near - angle + PI) / TAU).floor()
}

impl Heading {
    /// Reference yaws for `path`, and the offsets of `waypoints` (same order as the path's).
    pub fn new(path: &Path, waypoints: &WaypointSet) -> Heading {
        let segments = path.segments();
        let initial = segments
            .iter()
            .find_map(|s| direction_yaw(s.derivative(0.0)))
            .unwrap_or(0.0);
        let mut held = initial;
        let mut reference = Vec::with_capacity(segments.len());
        for segment in segments {
            // A line's direction; for a blend B′(½) lies along t0 + t1, the middle of its turn.
            let own = direction_yaw(segment.derivative(0.5));
            let yaw = own.map_or(held, |y| unwrap_near(y, held));
            reference.push(yaw);
            held = direction_yaw(segment.derivative(1.0)).map_or(yaw, |y| unwrap_near(y, yaw));
        }
        Heading {
            reference,
            offset: offset(path, waypoints),
        }
    }

    /// Unwrapped path-tangent yaw at `at`, from the displacement `step` over the last time
    /// step; a vertical (or zero) step keeps the segment's held yaw.
    pub fn tangent_yaw(&self, at: PathPoint, step: Vec3) -> f64 {
        let reference = self.reference[at.segment];
        direction_yaw(step).map_or(reference, |y| unwrap_near(y, reference))
    }

    /// Heading offset at LIPB parameter s, rad.
    pub fn offset(&self, s: f64) -> f64 {
        match &self.offset {
            None => 0.0,
            Some(Offset::Constant(c)) => *c,
            Some(Offset::Spline(spline)) => spline.value(s),
        }
    }
}

/// UUV Simulator's heading-offset function: for 2 waypoints the second one's offset; else a
/// cubic spline through wp0's offset at s_0, each interior waypoint's offset at its line-end
/// and blend-end knots, and the last waypoint's offset at s = 1.
fn offset(path: &Path, waypoints: &WaypointSet) -> Option<Offset> {
    let wps = waypoints.waypoints();
    if wps.iter().all(|w| w.heading == 0.0) {
        return None;
    }
    if wps.len() == 2 {
        return Some(Offset::Constant(wps[1].heading));
    }
    let values: Vec<f64> = std::iter::once(wps[0].heading)
        .chain(path.waypoint_of_segment().iter().map(|&i| wps[i].heading))
        .collect();
    CubicSpline::not_a_knot(path.knots(), &values).map(Offset::Spline)
}
