//! The inspection's metrics of a run along a path, beside the study's: how far the vehicle
//! was from the path (its distance to its projection, the projection searched near the last
//! one and never moving back, so a path that passes near itself is not confused), how fast it
//! went over ground, its heading against the path's at the projection, when it covered the
//! path, and the energy per metre. Computed from the log and the scenario's path alone, for
//! every controller alike.

use serde::Serialize;
use trajectory::PathGeometry;

use super::angle_difference;
use super::log::Log;

/// How far around the last projection the next is searched (m).
const WINDOW_M: f64 = 2.0;
/// The path counts as covered when the projection is this close to its end (m).
const END_M: f64 = 0.1;

/// A run's inspection metrics.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PathMetrics {
    /// Length of the path (m).
    pub path_length_m: f64,
    /// Whether the projection reached the path's end (within 0.1 m).
    pub completed: bool,
    /// When it did (s; NaN if it did not).
    pub completion_time_s: f64,
    /// Mean distance to the path (m).
    pub cross_track_mae_m: f64,
    /// Largest distance to the path (m).
    pub cross_track_max_m: f64,
    /// Largest speed over ground (m/s).
    pub ground_speed_max_mps: f64,
    /// Largest |ψ − ψ_path| at the projection (degrees).
    pub heading_error_max_deg: f64,
    /// The run's energy over the path's length (Wh/m).
    pub energy_per_metre_wh: f64,
    /// The energy spent until the path was covered (Wh; NaN if it was not).
    pub energy_to_completion_wh: f64,
}

impl PathMetrics {
    /// The metrics of `log` along `geometry`.
    pub fn of(log: &Log, geometry: &PathGeometry) -> PathMetrics {
        let length = geometry.length();
        let mut sigma = 0.0f64;
        let (mut sum, mut n, mut max_d, mut max_v, mut max_h) =
            (0.0, 0usize, 0.0f64, 0.0f64, 0.0f64);
        let (mut done, mut done_energy) = (f64::NAN, f64::NAN);
        let states = log
            .rows
            .iter()
            .map(|r| (r.t, &r.state, r.energy_wh))
            .chain([(log.end.t, &log.end.state, log.end.energy_wh)]);
        for (t, s, energy) in states {
            let p = [s[0], s[1], s[2]];
            sigma = geometry.project(&p, sigma, WINDOW_M).max(sigma);
            let at = geometry.at(sigma);
            let d = (0..3)
                .map(|i| (p[i] - at.position[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            sum += d;
            n += 1;
            max_d = max_d.max(d);
            max_v = max_v.max((s[6] * s[6] + s[7] * s[7] + s[8] * s[8]).sqrt());
            max_h = max_h.max(angle_difference(s[5], at.yaw).abs());
            if done.is_nan() && sigma >= length - END_M {
                done = t;
                done_energy = energy;
            }
        }
        PathMetrics {
            path_length_m: length,
            completed: done.is_finite(),
            completion_time_s: done,
            cross_track_mae_m: if n > 0 { sum / n as f64 } else { f64::NAN },
            cross_track_max_m: max_d,
            ground_speed_max_mps: max_v,
            heading_error_max_deg: max_h.to_degrees(),
            energy_per_metre_wh: log.end.energy_wh / length,
            energy_to_completion_wh: done_energy,
        }
    }

    /// The metrics of `log` along its scenario's path, if it has one that loads.
    pub fn of_scenario_path(log: &Log) -> Option<PathMetrics> {
        let reference = log.scenario.reference.load().ok()?;
        let geometry = PathGeometry::from_trajectory(reference.trajectory()?).ok()?;
        Some(PathMetrics::of(log, &geometry))
    }
}
