//! How a waypoint set becomes a trajectory: blend radius, time law, duration, start time.

use crate::error::TrajectoryError;
use serde::{Deserialize, Serialize};

/// UUV Simulator's default LIPB blend radius, m (`lipb_interpolator.py`: `self._radius = 10`).
pub const DEFAULT_RADIUS_M: f64 = 10.0;

/// Default length of the smooth start and stop ramps of the arc-length time law, s.
pub const DEFAULT_RAMP_S: f64 = 4.0;

/// How time advances along the path.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum TimeLaw {
    /// UUV Simulator's law: the path parameter s = (t − t0)/T is linear in time. The speed is
    /// exact on lines but varies on blends, which are not arc-length parametrised.
    #[default]
    Lipb,
    /// Constant speed along the true arc length, with optional smooth (C¹) start and stop
    /// ramps: the speed itself is bounded by the smallest `max_forward_speed`.
    ArcLength,
}

impl TimeLaw {
    /// The name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            TimeLaw::Lipb => "lipb",
            TimeLaw::ArcLength => "arc-length",
        }
    }

    /// Parse `lipb` or `arc-length`.
    pub fn from_name(name: &str) -> Option<TimeLaw> {
        match name {
            "lipb" => Some(TimeLaw::Lipb),
            "arc-length" => Some(TimeLaw::ArcLength),
            _ => None,
        }
    }
}

/// Options of [`crate::Trajectory::new`]; every field has a documented default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrajectoryOptions {
    /// Blend radius R, m (default 10, UUV Simulator's); each blend uses min(R, half the
    /// adjacent segments).
    pub radius: f64,
    /// Time law (default LIPB).
    pub time_law: TimeLaw,
    /// Length of each smooth start/stop ramp of the arc-length law, s (default 4; 0 = none).
    pub ramp_s: f64,
    /// Duration, s; default: Σℓ / mean max_forward_speed (LIPB) or from the speed and ramps.
    pub duration: Option<f64>,
    /// Time at which the trajectory starts, s (default 0).
    pub start_time: f64,
}

impl Default for TrajectoryOptions {
    fn default() -> Self {
        TrajectoryOptions {
            radius: DEFAULT_RADIUS_M,
            time_law: TimeLaw::Lipb,
            ramp_s: DEFAULT_RAMP_S,
            duration: None,
            start_time: 0.0,
        }
    }
}

impl TrajectoryOptions {
    /// Reject values out of range, naming the option and the value.
    pub fn validate(&self) -> Result<(), TrajectoryError> {
        let bad =
            |name: &'static str, message: String| Err(TrajectoryError::Option { name, message });
        if !(self.radius.is_finite() && self.radius > 0.0) {
            return bad(
                "radius",
                format!("must be a positive number of metres, got {}", self.radius),
            );
        }
        if !(self.ramp_s.is_finite() && self.ramp_s >= 0.0) {
            return bad(
                "ramp_s",
                format!("must be a number of seconds ≥ 0, got {}", self.ramp_s),
            );
        }
        if let Some(d) = self.duration {
            if !(d.is_finite() && d > 0.0) {
                return bad(
                    "duration",
                    format!("must be a positive number of seconds, got {d}"),
                );
            }
        }
        if !self.start_time.is_finite() {
            return bad(
                "start_time",
                format!("must be finite, got {}", self.start_time),
            );
        }
        Ok(())
    }
}
