//! A controller's configuration: the TOML of `configs/controllers/*.toml` (one per variant,
//! the paper's values), validated, and overridable field by field (`solver.tol=1e-6`).

use std::fmt;
use std::path::Path;

use ocp::{HessianMode, Settings};
use serde::{Deserialize, Serialize};

use crate::formulation::{Formulation, RateReference, Terminal};
use crate::mpc_solver::WarmStart;
use crate::overrides::{apply_override, parse_toml};
use crate::variant::Variant;

/// The embedded configurations of the four variants.
pub const PAPER_CONFIGS: [(Variant, &str); 4] = [
    (
        Variant::CoMpc1,
        include_str!("../../../configs/controllers/co-mpc1.toml"),
    ),
    (
        Variant::EoMpc1,
        include_str!("../../../configs/controllers/eo-mpc1.toml"),
    ),
    (
        Variant::EoMpc2,
        include_str!("../../../configs/controllers/eo-mpc2.toml"),
    ),
    (
        Variant::EoMpc3,
        include_str!("../../../configs/controllers/eo-mpc3.toml"),
    ),
];

/// Everything a controller is built from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerConfig {
    /// The study's cost function.
    pub variant: Variant,
    /// Control rate R_c (Hz); one shooting interval is 1/R_c.
    pub rate_hz: f64,
    /// Horizons and integration.
    pub horizon: HorizonConfig,
    /// Cost weights.
    pub weights: WeightsConfig,
    /// Bounds and path constraints.
    pub constraints: ConstraintsConfig,
    /// How the reference enters.
    pub reference: ReferenceConfig,
    /// The interior-point solver.
    pub solver: SolverConfig,
    /// Algorithm 5: what happens when a solve fails.
    pub failure: FailureConfig,
    /// The current and disturbance estimator (off unless enabled: the study plans in still
    /// water from the measurement).
    #[serde(default)]
    pub estimator: estimate::EstimatorConfig,
}

/// Horizons and integration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HorizonConfig {
    /// N_p.
    pub prediction: usize,
    /// N_c ≤ N_p (move blocking).
    pub control: usize,
    /// RK4 substeps per interval.
    pub substeps: usize,
    /// Every interval after the first this long (s): a non-uniform grid that keeps the
    /// horizon's length at any control rate (e.g. 0.2 at 50 Hz: 0.02 s, then 0.2 s each);
    /// absent: every interval is the control period 1/R_c (the study).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stage_s: Option<f64>,
}

/// Cost weights (SPEC §5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeightsConfig {
    /// Diagonal of Q (12).
    pub q: [f64; 12],
    /// Diagonal of R (6).
    pub r: [f64; 6],
    /// γ₁ (power term).
    pub gamma1: f64,
    /// γ₂ (R_δ = γ₂ R).
    pub gamma2: f64,
    /// γ₃ (Q_f = γ₃ Q).
    pub gamma3: f64,
}

/// Bounds and path constraints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintsConfig {
    /// |x|, |y|, |z| ≤ this (m).
    pub position_bound: f64,
    /// |f_T,j| ≤ this (N).
    pub thrust_bound: f64,
    /// The thrusters' hardware limit (N): the cap of relaxation and of every command.
    pub thrust_hardware_limit: f64,
    /// p(f_T, ν) ≥ this (W).
    pub power_min: f64,
    /// p(f_T, ν) ≤ this (W).
    pub power_max: f64,
    /// The power constraint on/off; absent means the variant's default (on for EO-MPC1/3).
    #[serde(default)]
    pub power_constraint: Option<bool>,
    /// Terminal equality ζ(N_p) = ζ_d or none.
    pub terminal: Terminal,
}

/// How the reference enters the problem.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceConfig {
    /// Δf_T at k = 0 against zero (the paper) or the previous command.
    pub rate_reference: RateReference,
    /// One target for the whole horizon (the paper) or a per-stage preview.
    pub mode: ReferenceMode,
    /// The target is the reference at t + lookahead (s); 0 is the paper.
    pub lookahead_s: f64,
}

/// Constant target or preview.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReferenceMode {
    /// ζ_d constant over the horizon (the paper's P = [ζ_init; ζ_target]).
    Constant,
    /// ζ_d(k) = reference at t + lookahead + k Δt.
    Preview,
}

/// Solver options.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverConfig {
    /// Exact dynamics Hessian or Gauss–Newton.
    pub hessian: HessianMode,
    /// Convergence tolerance (scaled, as IPOPT's `tol`).
    pub tol: f64,
    /// Iteration limit of a normal solve (Algorithm 5 raises it after failures). Ours is 100
    /// where the study's IPOPT had 3000; a solve stopped by the limit whose best iterate meets
    /// the acceptable tolerance (1e-6) is reported as `AcceptableSolved`, not as a failure.
    pub max_iter: usize,
    /// The deadline of one solve (ms of wall time): a solve that reaches it returns its best
    /// iterate if feasible, else the fallback. Absent: the control period less
    /// [`DEADLINE_MARGIN`] of it; `inf` for none.
    #[serde(default)]
    pub max_time_ms: Option<f64>,
    /// Warm start from the previous solution.
    pub warm_start: WarmStartConfig,
    /// One Newton step per control instant (real-time iteration).
    pub real_time_iteration: bool,
    /// Threads for the stages' derivatives: 1, or 2 to give half of them to a helper thread
    /// (same numbers, about a quarter less time on a 2-core machine); absent: 1.
    #[serde(default = "one")]
    pub stage_threads: usize,
}

fn one() -> usize {
    1
}

/// Warm-start choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WarmStartConfig {
    /// Cold start every step.
    None,
    /// Shift the primal solution (CasADi's Algorithm 6).
    Primal,
    /// Shift primal and dual solution.
    PrimalDual,
}

/// The share of the control period kept free of the solve by the default deadline (for
/// reading the state and sending the command): 20 %, 160 ms of a 200 ms period.
pub const DEADLINE_MARGIN: f64 = 0.2;

/// What is sent when a step has no solution of its own.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Fallback {
    /// The last successful plan shifted by the steps since it was made, while it lasts, then
    /// zero thrust (ours, and the node's default).
    #[default]
    ShiftedPlan,
    /// Zero thrust at once (the study's Algorithm 5).
    Zero,
}

/// Algorithm 5.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FailureConfig {
    /// The command of a step without a solution; absent: `shifted-plan`.
    #[serde(default)]
    pub fallback: Fallback,
    /// max_iter grows by this per consecutive failure on the iteration limit.
    pub max_iter_step: usize,
    /// … up to this.
    pub max_iter_cap: usize,
    /// Bounds are relaxed by this factor per infeasible solve (1.05 = 5 %).
    pub relax_factor: f64,
    /// Cap of the position-bound relaxation (× the bound).
    pub state_relax_cap: f64,
}

/// The slowest control rate a configuration may ask for (Hz): one interval of 10 s.
pub const MIN_RATE_HZ: f64 = 0.1;
/// The fastest (Hz): one interval of 1 ms.
pub const MAX_RATE_HZ: f64 = 1000.0;

/// The key of this file that sets a [`crate::Formulation`] field, for errors.
fn config_key(formulation_field: &str) -> String {
    match formulation_field {
        "prediction_horizon" => "horizon.prediction".into(),
        "control_horizon" => "horizon.control".into(),
        "substeps" => "horizon.substeps".into(),
        "interval" => "rate_hz".into(),
        "rate_reference" => "reference.rate_reference".into(),
        f @ ("q" | "r" | "gamma1" | "gamma2" | "gamma3") => format!("weights.{f}"),
        f => format!("constraints.{f}"),
    }
}

/// A configuration problem: which file, which field, what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigError {
    /// Where the configuration came from.
    pub source: String,
    /// The field (dotted path), if known.
    pub field: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.field {
            Some(field) => write!(f, "{}: `{field}`: {}", self.source, self.message),
            None => write!(f, "{}: {}", self.source, self.message),
        }
    }
}

impl std::error::Error for ConfigError {}

impl ControllerConfig {
    /// The embedded paper configuration of a variant.
    pub fn paper(variant: Variant) -> Self {
        let (_, text) = PAPER_CONFIGS
            .iter()
            .find(|(v, _)| *v == variant)
            .expect("all variants embedded");
        Self::from_toml_str(text, &format!("embedded {}", variant.slug()))
            .expect("embedded configs are valid")
    }

    /// Parse and validate TOML.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Self, ConfigError> {
        let value = parse_toml(text, source)?;
        Self::from_value(value, source)
    }

    /// Read, parse and validate a TOML file.
    pub fn from_toml_file(path: &Path) -> Result<Self, ConfigError> {
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ConfigError {
            source: source.clone(),
            field: None,
            message: format!("cannot read: {e}"),
        })?;
        Self::from_toml_str(&text, &source)
    }

    /// Parse a configuration, apply `key=value` overrides (dotted paths, TOML values), validate.
    pub fn with_overrides(
        text: &str,
        source: &str,
        overrides: &[String],
    ) -> Result<Self, ConfigError> {
        let mut value = parse_toml(text, source)?;
        for o in overrides {
            apply_override(&mut value, o).map_err(|(field, message)| ConfigError {
                source: format!("override `{o}`"),
                field,
                message,
            })?;
        }
        Self::from_value(value, source).map_err(|mut e| {
            // Say which override set the refused field, as the user typed it.
            let key = |o: &String| o.split_once('=').map(|(k, _)| k.trim().to_string());
            if let Some(o) = overrides.iter().rev().find(|o| key(o) == e.field) {
                e.message.push_str(&format!(" (set by `{o}`)"));
            }
            e
        })
    }

    fn from_value(mut value: toml::Value, source: &str) -> Result<Self, ConfigError> {
        // One file may also carry the ROS 2 node's `[node]` table: it is the node's to read.
        if let Some(t) = value.as_table_mut() {
            t.remove("node");
        }
        let cfg: ControllerConfig =
            crate::toml_fields::from_value(value).map_err(|e| ConfigError {
                source: source.into(),
                field: e.field,
                message: e.message,
            })?;
        cfg.validate().map_err(|(field, message)| ConfigError {
            source: source.into(),
            field: Some(field),
            message,
        })?;
        Ok(cfg)
    }

    /// Check every value; the error names the field.
    pub fn validate(&self) -> Result<(), (String, String)> {
        let bad = |f: &str, m: String| Err((f.to_string(), m));
        self.estimator.validate()?;
        if let Some(h) = self.horizon.stage_s {
            if !(h.is_finite() && h >= self.interval() && h <= 60.0) {
                return bad(
                    "horizon.stage_s",
                    format!(
                        "must be at least the control period {} s and at most 60 s, got {h}",
                        self.interval()
                    ),
                );
            }
        }
        if !(MIN_RATE_HZ..=MAX_RATE_HZ).contains(&self.rate_hz) {
            return bad(
                "rate_hz",
                format!(
                    "must be a rate in [{MIN_RATE_HZ}, {MAX_RATE_HZ}] Hz, got {}",
                    self.rate_hz
                ),
            );
        }
        if !(self.reference.lookahead_s.is_finite() && self.reference.lookahead_s >= 0.0) {
            return bad(
                "reference.lookahead_s",
                format!("must be ≥ 0 seconds, got {}", self.reference.lookahead_s),
            );
        }
        let c = &self.constraints;
        if !(c.thrust_hardware_limit.is_finite() && c.thrust_hardware_limit > 0.0) {
            return bad(
                "constraints.thrust_hardware_limit",
                format!("must be > 0 N, got {}", c.thrust_hardware_limit),
            );
        }
        if c.thrust_bound > c.thrust_hardware_limit {
            return bad(
                "constraints.thrust_bound",
                format!(
                    "{} N exceeds the hardware limit {} N",
                    c.thrust_bound, c.thrust_hardware_limit
                ),
            );
        }
        let s = &self.solver;
        if !(s.tol.is_finite() && s.tol > 0.0) {
            return bad("solver.tol", format!("must be > 0, got {}", s.tol));
        }
        if s.max_iter == 0 {
            return bad("solver.max_iter", "must be at least 1".into());
        }
        if let Some(t) = s.max_time_ms {
            if !(t > 0.0) {
                return bad(
                    "solver.max_time_ms",
                    format!("must be > 0 ms (inf for no deadline), got {t}"),
                );
            }
        }
        if !(1..=2).contains(&s.stage_threads) {
            return bad(
                "solver.stage_threads",
                format!("must be 1 or 2, got {}", s.stage_threads),
            );
        }
        let f = &self.failure;
        if !(f.relax_factor.is_finite() && f.relax_factor >= 1.0) {
            return bad(
                "failure.relax_factor",
                format!("must be ≥ 1, got {}", f.relax_factor),
            );
        }
        if !(f.state_relax_cap.is_finite() && f.state_relax_cap >= 1.0) {
            return bad(
                "failure.state_relax_cap",
                format!("must be ≥ 1, got {}", f.state_relax_cap),
            );
        }
        if f.max_iter_cap < s.max_iter {
            return bad(
                "failure.max_iter_cap",
                format!("must be ≥ solver.max_iter ({})", s.max_iter),
            );
        }
        self.formulation()
            .validate()
            .map_err(|e| (config_key(e.field), e.message))?;
        Ok(())
    }

    /// Δt = 1/R_c.
    pub fn interval(&self) -> f64 {
        1.0 / self.rate_hz
    }

    /// The deadline of one solve (s): `solver.max_time_ms`, else the control period less
    /// [`DEADLINE_MARGIN`] of it.
    pub fn deadline_s(&self) -> f64 {
        self.solver
            .max_time_ms
            .map_or(self.interval() * (1.0 - DEADLINE_MARGIN), |ms| ms * 1e-3)
    }

    /// The optimal-control problem's data.
    pub fn formulation(&self) -> Formulation {
        Formulation {
            variant: self.variant,
            prediction_horizon: self.horizon.prediction,
            control_horizon: self.horizon.control,
            interval: self.interval(),
            substeps: self.horizon.substeps,
            stage_interval: self.horizon.stage_s,
            q: self.weights.q,
            r: self.weights.r,
            gamma1: self.weights.gamma1,
            gamma2: self.weights.gamma2,
            gamma3: self.weights.gamma3,
            position_bound: self.constraints.position_bound,
            thrust_bound: self.constraints.thrust_bound,
            power_min: self.constraints.power_min,
            power_max: self.constraints.power_max,
            power_constraint: self.constraints.power_constraint,
            terminal: self.constraints.terminal,
            rate_reference: self.reference.rate_reference,
        }
    }

    /// The solver settings of a normal step.
    pub fn settings(&self) -> Settings {
        Settings {
            tol: self.solver.tol,
            max_iter: self.solver.max_iter,
            max_time: self.deadline_s(),
            hessian: self.solver.hessian,
            real_time_iteration: self.solver.real_time_iteration,
            stage_threads: self.solver.stage_threads,
            ..Settings::default()
        }
    }

    /// The warm start of a step after a successful one.
    pub fn warm_start(&self) -> WarmStart {
        match self.solver.warm_start {
            WarmStartConfig::None => WarmStart::Cold,
            WarmStartConfig::Primal => WarmStart::ShiftPrimal,
            WarmStartConfig::PrimalDual => WarmStart::ShiftPrimalDual,
        }
    }
}
