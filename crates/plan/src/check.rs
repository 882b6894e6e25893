//! A plan checked against the inspection limits without the solver: the distance of each
//! planned position to the path and the heading against the path's, both at the position's own
//! projection (found from the path alone, as a run's metrics find it), the speed over ground,
//! the plan's progress point σ (which must stay within the corridor of the position and move
//! only forward), roll and pitch, the thrusts, the duration, the end; and each stage
//! re-integrated with the model from the planned state and thrust, so that the plan is a
//! motion the model can make.

use mpc::inspection::{InspectionLimits, Plan};
use serde::Serialize;
use trajectory::PathGeometry;
use uuv::Model;

/// The largest excursions of a plan.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PlanCheck {
    /// Largest distance from a planned position to the path (m).
    pub max_cross_track_m: f64,
    /// Largest speed over ground (m/s).
    pub max_ground_speed_mps: f64,
    /// Largest heading error (degrees): |ψ − ψ_path| at the position's projection.
    pub max_heading_error_deg: f64,
    /// Largest distance from a planned position to its progress point P(σ) (m).
    pub max_progress_offset_m: f64,
    /// Largest backward step of σ between stages (m; 0 when σ only moves forward).
    pub max_progress_backstep_m: f64,
    /// Largest |roll| or |pitch| (degrees).
    pub max_roll_pitch_deg: f64,
    /// Largest |f_j| (N).
    pub max_thrust_n: f64,
    /// The plan's duration (s).
    pub duration_s: f64,
    /// Distance of the last position to the path's end (m).
    pub end_distance_m: f64,
    /// Speed at the end (m/s).
    pub end_speed_mps: f64,
    /// Largest ‖ζ_{k+1} − F(ζ_k, f_k)‖∞ over the stages (the model re-integrated).
    pub max_defect: f64,
}

impl PlanCheck {
    /// The limits it breaks by more than `slack` (relative, e.g. 1e-6), by name.
    pub fn violations(&self, limits: &InspectionLimits, budget_s: f64, slack: f64) -> Vec<String> {
        let mut v = Vec::new();
        let mut over = |name: &str, value: f64, limit: f64| {
            if value > limit * (1.0 + slack) + slack {
                v.push(format!("{name} {value} > {limit}"));
            }
        };
        over(
            "cross-track (m)",
            self.max_cross_track_m,
            limits.cross_track_m,
        );
        over(
            "progress point offset (m)",
            self.max_progress_offset_m,
            limits.cross_track_m,
        );
        over("progress backstep (m)", self.max_progress_backstep_m, 0.0);
        over(
            "ground speed (m/s)",
            self.max_ground_speed_mps,
            limits.max_ground_speed_mps,
        );
        over(
            "heading error (deg)",
            self.max_heading_error_deg,
            limits
                .heading_band()
                .max(mpc::inspection::heading::MIN_HEADING_BAND)
                .to_degrees(),
        );
        over(
            "roll/pitch (deg)",
            self.max_roll_pitch_deg,
            limits.max_roll_pitch_deg,
        );
        over("thrust (N)", self.max_thrust_n, limits.thrust_bound_n);
        over("duration (s)", self.duration_s, budget_s);
        over(
            "distance to the end (m)",
            self.end_distance_m,
            limits.cross_track_m + mpc::inspection::path_nlp::END_TOLERANCE,
        );
        v
    }
}

/// Check `plan` along `geometry` with the model `model` in the world-frame `current`
/// (`substeps` RK4 steps per stage).
pub fn check_plan(
    plan: &Plan,
    geometry: &PathGeometry,
    model: &Model,
    current: &[f64; 3],
    substeps: usize,
) -> PlanCheck {
    let mut c = PlanCheck {
        duration_s: plan.duration(),
        ..PlanCheck::default()
    };
    let mut near = 0.0;
    for (k, s) in plan.states.iter().enumerate() {
        let p = [s[0], s[1], s[2]];
        // the projection, searched around the previous one (the path may pass itself)
        near = geometry.project(&p, near, 3.0);
        let q = geometry.at(near);
        let d = (0..3)
            .map(|i| (p[i] - q.position[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        c.max_cross_track_m = c.max_cross_track_m.max(d);
        let speed = (s[6] * s[6] + s[7] * s[7] + s[8] * s[8]).sqrt();
        c.max_ground_speed_mps = c.max_ground_speed_mps.max(speed);
        if k > 0 {
            let sigma = plan.sigma[k];
            let at = geometry.at(sigma);
            let offset = (0..3)
                .map(|i| (p[i] - at.position[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            c.max_progress_offset_m = c.max_progress_offset_m.max(offset);
            c.max_heading_error_deg = c
                .max_heading_error_deg
                .max((s[5] - q.yaw).abs().to_degrees());
            c.max_progress_backstep_m = c.max_progress_backstep_m.max(plan.sigma[k - 1] - sigma);
        }
        c.max_roll_pitch_deg = c
            .max_roll_pitch_deg
            .max(s[3].abs().to_degrees())
            .max(s[4].abs().to_degrees());
        if let Some(f) = plan.thrust.get(k) {
            c.max_thrust_n = f.iter().fold(c.max_thrust_n, |m, v| m.max(v.abs()));
            let h = plan.t[k + 1] - plan.t[k];
            let next = uuv::rk4::interval_in_current(model, s, f, h, substeps, current);
            let defect = next
                .iter()
                .zip(&plan.states[k + 1])
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            c.max_defect = c.max_defect.max(defect);
        }
    }
    if let Some(last) = plan.states.last() {
        let end = geometry.at(geometry.length()).position;
        c.end_distance_m = (0..3)
            .map(|i| (last[i] - end[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        c.end_speed_mps = (last[6] * last[6] + last[7] * last[7] + last[8] * last[8]).sqrt();
    }
    c
}
