//! EO-PF's configuration (`configs/controllers/eo-pf.toml`, embedded; overridable field by
//! field), validated with errors that name the field.

use serde::{Deserialize, Serialize};

use crate::config::ConfigError;
use crate::inspection::{InspectionLimits, PathCost};
use crate::overrides::load_with_overrides;

/// The embedded default.
pub const EO_PF_TOML: &str = include_str!("../../../../configs/controllers/eo-pf.toml");

/// EO-PF's configuration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathFollowerConfig {
    /// What the inspection allows.
    pub inspection: InspectionLimits,
    /// The receding horizon.
    pub horizon: HorizonConfig,
    /// The energy and regularisation.
    pub cost: PathCost,
    /// The pull to the schedule.
    pub guidance: GuidanceConfig,
    /// The solver.
    pub solver: FollowerSolver,
    /// What the model knows of the sea.
    #[serde(default)]
    pub model: FollowerModel,
    /// The current and disturbance estimator (off unless enabled).
    #[serde(default)]
    pub estimator: estimate::EstimatorConfig,
}

/// The receding horizon.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HorizonConfig {
    /// Stages N.
    pub stages: usize,
    /// Stage length and control period (s).
    pub stage_s: f64,
    /// RK4 substeps per stage.
    pub substeps: usize,
    /// The first stage with the corridor's rows.
    pub first_corridor_stage: usize,
    /// The first stage with the speed row, if earlier than the corridor's other rows (none, or
    /// a later stage: with them).
    #[serde(default)]
    pub first_speed_stage: Option<usize>,
    /// How much narrower than the plan's the heading band is on the predicted states (°): a
    /// margin for the model's error against the plant and the stages before the rows.
    #[serde(default)]
    pub heading_margin_deg: f64,
    /// How much lower than the inspection's the roll and pitch bound is on the predicted
    /// states (°): a margin for the model's error against the plant.
    #[serde(default)]
    pub roll_pitch_margin_deg: f64,
}

/// The pull to the schedule.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GuidanceConfig {
    /// W per m² of (σ_k − σ*_k).
    pub weight_w_per_m2: f64,
    /// W per metre a stage at or past the time budget is short of the path's end (the
    /// budget's penalty, [`crate::inspection::Deadline`]); 0: none.
    #[serde(default)]
    pub deadline_w_per_m: f64,
    /// W per m² of (z_k − z_plan(t + k h))², with a plan: its use of the corridor's depth;
    /// 0: none.
    #[serde(default)]
    pub depth_weight_w_per_m2: f64,
    /// W per m² of the offset across the path from the plan's position at t + k h, with a
    /// plan: its line through the corridor; 0: none.
    #[serde(default)]
    pub lateral_weight_w_per_m2: f64,
    /// With a plan: its schedule (σ and position) compressed in time to end this many seconds
    /// before its own end, a margin for the closed loop's lag behind it; 0: the plan's own.
    #[serde(default)]
    pub finish_early_s: f64,
}

/// The solver's options.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FollowerSolver {
    /// Convergence tolerance.
    pub tol: f64,
    /// Iteration limit per step.
    pub max_iter: usize,
    /// Exact dynamics Hessian or Gauss–Newton.
    #[serde(default = "exact")]
    pub hessian: ocp::HessianMode,
    /// The barrier parameter a warm-started solve begins with (the solver's `mu_warm`).
    #[serde(default = "mu_warm")]
    pub mu_warm: f64,
    /// Print every solve's iteration log to standard error (the solver's `verbose`).
    #[serde(default)]
    pub verbose: bool,
}

fn exact() -> ocp::HessianMode {
    ocp::HessianMode::Exact
}

fn mu_warm() -> f64 {
    ocp::Settings::default().mu_warm
}

/// What the follower's model knows of the sea.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FollowerModel {
    /// A constant world-frame current the model predicts with (m/s) — given, the way the plan
    /// is given one (`eompc plan --current`), not estimated. Zero: the study's model. In a
    /// current the model integrates in the water's frame (`uuv::rk4::interval_in_current`).
    #[serde(default)]
    pub current_world_mps: [f64; 3],
    /// With the estimator: predict with its current in the model (integrated in the water's
    /// frame, its drag at every predicted attitude and speed) and only its bias as a thrust,
    /// instead of the whole disturbance as one thrust frozen at the estimated state.
    #[serde(default)]
    pub estimated_current: bool,
}

impl PathFollowerConfig {
    /// Parse `text` (from `source`), apply `key=value` overrides, validate.
    pub fn with_overrides(
        text: &str,
        source: &str,
        overrides: &[String],
    ) -> Result<Self, ConfigError> {
        load_with_overrides(text, source, overrides, PathFollowerConfig::validate)
    }

    /// Check every value; the error names the field.
    pub fn validate(&self) -> Result<(), (String, String)> {
        self.inspection.validate()?;
        self.cost.validate()?;
        self.estimator.validate()?;
        let bad = |f: &str, m: String| Err((f.to_string(), m));
        if self.estimator.enabled && self.model.current_world_mps != [0.0; 3] {
            return bad(
                "estimator.enabled",
                "the model is given a known current (model.current_world_mps); estimate it or \
                 give it, not both"
                    .into(),
            );
        }
        if self.model.estimated_current && !self.estimator.enabled {
            return bad(
                "model.estimated_current",
                "needs the estimator (estimator.enabled = true)".into(),
            );
        }
        let h = &self.horizon;
        if !(2..=1000).contains(&h.stages) {
            return bad(
                "horizon.stages",
                format!("must be 2 to 1000, got {}", h.stages),
            );
        }
        if !(h.stage_s.is_finite() && h.stage_s >= 0.001 && h.stage_s <= 5.0) {
            return bad(
                "horizon.stage_s",
                format!("must be in [0.001, 5] s, got {}", h.stage_s),
            );
        }
        if !(1..=32).contains(&h.substeps) {
            return bad(
                "horizon.substeps",
                format!("must be 1 to 32, got {}", h.substeps),
            );
        }
        if !(1..=h.stages).contains(&h.first_corridor_stage) {
            return bad(
                "horizon.first_corridor_stage",
                format!(
                    "must be 1 to horizon.stages ({}), got {}",
                    h.stages, h.first_corridor_stage
                ),
            );
        }
        if let Some(s) = h.first_speed_stage {
            if !(1..=h.stages).contains(&s) {
                return bad(
                    "horizon.first_speed_stage",
                    format!("must be 1 to horizon.stages ({}), got {s}", h.stages),
                );
            }
        }
        if !(h.heading_margin_deg.is_finite() && (0.0..=10.0).contains(&h.heading_margin_deg)) {
            return bad(
                "horizon.heading_margin_deg",
                format!("must be 0 to 10°, got {}", h.heading_margin_deg),
            );
        }
        if !(h.roll_pitch_margin_deg.is_finite() && (0.0..=5.0).contains(&h.roll_pitch_margin_deg))
        {
            return bad(
                "horizon.roll_pitch_margin_deg",
                format!("must be 0 to 5°, got {}", h.roll_pitch_margin_deg),
            );
        }
        let w = self.guidance.weight_w_per_m2;
        if !(w.is_finite() && w > 0.0) {
            return bad(
                "guidance.weight_w_per_m2",
                format!("must be positive, got {w}"),
            );
        }
        for (field, w) in [
            (
                "guidance.depth_weight_w_per_m2",
                self.guidance.depth_weight_w_per_m2,
            ),
            (
                "guidance.lateral_weight_w_per_m2",
                self.guidance.lateral_weight_w_per_m2,
            ),
            ("guidance.deadline_w_per_m", self.guidance.deadline_w_per_m),
            ("guidance.finish_early_s", self.guidance.finish_early_s),
        ] {
            if !(w.is_finite() && w >= 0.0) {
                return bad(field, format!("must be zero or positive, got {w}"));
            }
        }
        if !(self.solver.tol.is_finite() && self.solver.tol > 0.0) {
            return bad(
                "solver.tol",
                format!("must be positive, got {}", self.solver.tol),
            );
        }
        if let Some(v) = self
            .model
            .current_world_mps
            .iter()
            .find(|v| !(v.is_finite() && v.abs() <= 5.0))
        {
            return bad(
                "model.current_world_mps",
                format!("each component must be within ±5 m/s, got {v}"),
            );
        }
        if !(1..=10_000).contains(&self.solver.max_iter) {
            return bad(
                "solver.max_iter",
                format!("must be 1 to 10000, got {}", self.solver.max_iter),
            );
        }
        Ok(())
    }
}
