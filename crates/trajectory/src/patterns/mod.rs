//! Pattern generators for net-pen work. Each gives a list of points in the world frame (z up);
//! a [`Route`] chains them into one waypoint list.

mod arc;
mod half_circle;
mod helix;
mod lawn_mower;
mod net_approach;
mod route;

pub use arc::{DepthKnot, PenArc};
pub use half_circle::{HalfCircle, Turn};
pub use helix::Helix;
pub use lawn_mower::LawnMower;
pub use net_approach::NetApproach;
pub use route::Route;

use crate::error::PatternError;
use crate::vec3::Vec3;

/// Points on a circle of `radius` about (cx, cy) from angle `a0` to `a1` (rad, CCW from +x;
/// a1 < a0 runs clockwise), z linear in the angle from `z0` to `z1`; `segments` ≥ 1 equal
/// steps, both ends included.
pub fn arc_points(
    centre: [f64; 2],
    radius: f64,
    (a0, a1): (f64, f64),
    (z0, z1): (f64, f64),
    segments: usize,
) -> Vec<Vec3> {
    (0..=segments)
        .map(|i| {
            let f = i as f64 / segments as f64;
            let a = a0 + f * (a1 - a0);
            [
                centre[0] + radius * a.cos(),
                centre[1] + radius * a.sin(),
                z0 + f * (z1 - z0),
            ]
        })
        .collect()
}

/// Fail unless `value` is finite and positive.
fn positive(pattern: &'static str, name: &str, value: f64) -> Result<(), PatternError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(PatternError {
            pattern,
            message: format!("`{name}` must be positive, got {value}"),
        })
    }
}

/// Fail unless every value is finite.
fn finite(pattern: &'static str, values: &[(&str, f64)]) -> Result<(), PatternError> {
    match values.iter().find(|(_, v)| !v.is_finite()) {
        None => Ok(()),
        Some((name, v)) => Err(PatternError {
            pattern,
            message: format!("`{name}` must be finite, got {v}"),
        }),
    }
}

/// Fail unless `count` ≥ 1.
fn at_least_one(pattern: &'static str, name: &str, count: usize) -> Result<(), PatternError> {
    if count >= 1 {
        Ok(())
    } else {
        Err(PatternError {
            pattern,
            message: format!("`{name}` must be at least 1, got 0"),
        })
    }
}
