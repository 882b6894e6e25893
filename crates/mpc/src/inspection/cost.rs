//! The cost of moving along the path, shared by the planner and the path follower: the
//! thrusters' energy (Eq. 34 per thruster, smoothed at 0) and the regularisation that makes
//! the optimum an isolated point (the lag of the progress point, the offset from the centre
//! line, the heading error), with the objective's scale for the solver.

use serde::{Deserialize, Serialize};
use trajectory::PathGeometry;
use uuv::power::PowerModel;
use uuv::{Model, NX};

use super::heading::heading_weight;
use super::path_nlp::Regularisation;
use super::{InspectionLimits, PathNlp, ThrusterPower};

/// The cost's smoothing and regularisation (`[cost]` of `configs/plan.toml` and
/// `configs/controllers/eo-pf.toml`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathCost {
    /// ε of the smoothed |f|^{3/2} (N).
    pub thrust_eps_n: f64,
    /// The along-track lag's weight (W/m²).
    pub lag_weight_w_per_m2: f64,
    /// The cross-track offset's weight (W/m²).
    pub cross_weight_w_per_m2: f64,
    /// The heading error's weight (W/rad²).
    pub heading_weight_w_per_rad2: f64,
    /// The objective in units of 1/scale joules for the solver (its barrier and tolerances
    /// are set against the objective's size).
    #[serde(default = "unit")]
    pub objective_scale: f64,
}

fn unit() -> f64 {
    1.0
}

impl PathCost {
    /// Check every value; the error names the field (under `cost.`).
    pub fn validate(&self) -> Result<(), (String, String)> {
        let bad = |f: &str, m: String| Err((format!("cost.{f}"), m));
        if !(self.thrust_eps_n.is_finite() && self.thrust_eps_n > 0.0) {
            return bad(
                "thrust_eps_n",
                format!("must be positive, got {}", self.thrust_eps_n),
            );
        }
        if !(self.objective_scale.is_finite() && self.objective_scale > 0.0) {
            return bad(
                "objective_scale",
                format!("must be positive, got {}", self.objective_scale),
            );
        }
        for (name, v) in [
            ("lag_weight_w_per_m2", self.lag_weight_w_per_m2),
            ("cross_weight_w_per_m2", self.cross_weight_w_per_m2),
            ("heading_weight_w_per_rad2", self.heading_weight_w_per_rad2),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(name, format!("must be ≥ 0, got {v}"));
            }
        }
        Ok(())
    }

    /// The regularisation's weights under `limits` (the heading's raised for a narrow band).
    pub fn regularisation(&self, limits: &InspectionLimits) -> Regularisation {
        Regularisation {
            lag: self.lag_weight_w_per_m2,
            cross: self.cross_weight_w_per_m2,
            heading: heading_weight(limits.heading_band(), self.heading_weight_w_per_rad2),
        }
    }

    /// The NLP along `geometry` of `stages` stages of `h` s (RK4 with `substeps`), from
    /// `start`, in the world-frame `current`, this cost's objective scaled.
    #[allow(clippy::too_many_arguments)]
    pub fn nlp(
        &self,
        model: Model,
        power: &PowerModel,
        geometry: PathGeometry,
        limits: &InspectionLimits,
        stages: usize,
        h: f64,
        substeps: usize,
        start: [f64; NX],
        current: [f64; 3],
    ) -> PathNlp {
        let mut nlp = PathNlp::new(
            model,
            geometry,
            limits.clone(),
            stages,
            h,
            substeps,
            ThrusterPower::new(power, self.thrust_eps_n),
            self.regularisation(limits),
            start,
            current,
        );
        nlp.set_objective_scale(self.objective_scale);
        nlp
    }
}
