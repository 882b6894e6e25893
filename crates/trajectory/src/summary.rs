//! The few numbers that describe a trajectory.

use crate::reference_trajectory::Trajectory;
use crate::vec3::Vec3;
use serde::Serialize;

/// Time step at which the speed is sampled for [`Summary::max_speed_mps`], s.
pub const SPEED_SAMPLE_S: f64 = 0.005;

/// Waypoint count, length, duration, sampled maximum speed, start and end.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Number of waypoints.
    pub waypoints: usize,
    /// True arc length of the path, m.
    pub length_m: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Largest reference speed ‖η̇₁‖ sampled every [`SPEED_SAMPLE_S`], m/s.
    pub max_speed_mps: f64,
    /// First point, m.
    pub start: Vec3,
    /// Last point, m.
    pub end: Vec3,
}

impl Trajectory {
    /// The trajectory's summary.
    pub fn summary(&self) -> Summary {
        Summary {
            waypoints: self.waypoints().len(),
            length_m: self.length(),
            duration_s: self.duration(),
            max_speed_mps: self.max_speed(SPEED_SAMPLE_S),
            start: self.position(self.start_time()),
            end: self.position(self.end_time()),
        }
    }

    /// The largest reference speed ‖η̇₁‖ sampled every `dt` seconds from t0 to the end, m/s.
    pub fn max_speed(&self, dt: f64) -> f64 {
        if !(dt.is_finite() && dt > 0.0) {
            return f64::NAN;
        }
        let steps = (self.duration() / dt).ceil() as usize;
        (0..=steps)
            .map(|i| (self.start_time() + i as f64 * dt).min(self.end_time()))
            .map(|t| crate::vec3::norm(self.world_velocity(t)))
            .fold(0.0, f64::max)
    }
}
