//! Time laws: where on the path the reference is at time t.

use crate::arc_length::ArcLength;
use crate::options::{TimeLaw, TrajectoryOptions};
use crate::path::{Path, PathPoint};

/// A time law with its constants resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Clock {
    /// s = (t − t0)/T, clamped to [0, 1] (UUV Simulator `wp_trajectory_generator.interpolate`).
    Lipb {
        /// t0, s.
        start: f64,
        /// T, s.
        duration: f64,
    },
    /// Distance along the path σ(t): smoothstep speed ramps of length `ramp` at both ends,
    /// constant `cruise_speed` between.
    ArcLength {
        /// t0, s.
        start: f64,
        /// T, s.
        duration: f64,
        /// Speed between the ramps, m/s.
        cruise_speed: f64,
        /// Length of each ramp, s (≤ T/2).
        ramp: f64,
        /// Path length, m.
        length: f64,
    },
}

impl Clock {
    /// Resolve the time law of `options` (already validated) for a path whose waypoints
    /// allow `speeds` (non-empty, positive).
    pub fn new(options: &TrajectoryOptions, path: &Path, arc: &ArcLength, speeds: &[f64]) -> Clock {
        let start = options.start_time;
        match options.time_law {
            TimeLaw::Lipb => {
                let mean = speeds.iter().sum::<f64>() / speeds.len() as f64;
                let duration = options.duration.unwrap_or(path.nominal_length() / mean);
                Clock::Lipb { start, duration }
            }
            TimeLaw::ArcLength => {
                let length = arc.total();
                let (duration, ramp, cruise_speed) = match options.duration {
                    Some(duration) => {
                        let ramp = options.ramp_s.min(duration / 2.0);
                        (duration, ramp, length / (duration - ramp))
                    }
                    None => {
                        let speed = speeds.iter().copied().fold(f64::INFINITY, f64::min);
                        let ramp = options.ramp_s.min(length / speed);
                        (length / speed + ramp, ramp, speed)
                    }
                };
                Clock::ArcLength {
                    start,
                    duration,
                    cruise_speed,
                    ramp,
                    length,
                }
            }
        }
    }

    /// t0, s.
    pub fn start(&self) -> f64 {
        match *self {
            Clock::Lipb { start, .. } | Clock::ArcLength { start, .. } => start,
        }
    }

    /// T, s.
    pub fn duration(&self) -> f64 {
        match *self {
            Clock::Lipb { duration, .. } | Clock::ArcLength { duration, .. } => duration,
        }
    }

    /// The path point at time t and the fraction of the path done (s for LIPB, σ/L for the
    /// arc-length law), both clamped to the ends.
    pub fn locate(&self, path: &Path, arc: &ArcLength, t: f64) -> (PathPoint, f64) {
        match *self {
            Clock::Lipb { start, duration } => {
                let s = ((t - start) / duration).clamp(0.0, 1.0);
                (path.locate(s), s)
            }
            Clock::ArcLength {
                start,
                duration,
                cruise_speed,
                ramp,
                length,
            } => {
                let tau = (t - start).clamp(0.0, duration);
                let sigma = distance(tau, duration, cruise_speed, ramp, length);
                (arc.locate(path, sigma), sigma / length)
            }
        }
    }
}

/// σ(τ) for a trapezoid-like speed profile whose ramps follow v = V (3x² − 2x³), x = τ/ramp.
fn distance(tau: f64, duration: f64, speed: f64, ramp: f64, length: f64) -> f64 {
    // Distance covered x of the way through a ramp: V·ramp·(x³ − x⁴/2).
    let ramp_distance = |x: f64| speed * ramp * (x.powi(3) - 0.5 * x.powi(4));
    if ramp > 0.0 && tau < ramp {
        ramp_distance(tau / ramp)
    } else if ramp > 0.0 && tau > duration - ramp {
        length - ramp_distance((duration - tau) / ramp)
    } else {
        speed * (tau - 0.5 * ramp)
    }
}
