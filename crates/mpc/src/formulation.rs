//! The MPC problem's data: horizons, weights, bounds and the options the paper leaves open
//! (SPEC §5). Everything is configuration; `Formulation::paper` gives the study's values.

use crate::variant::Variant;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The terminal constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Terminal {
    /// Terminal cost only (the default).
    None,
    /// Also ζ(N_p) = ζ_d (the paper lists it; often infeasible with a 3 s horizon).
    Hard,
}

/// What Δf_T at k = 0 is measured against.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RateReference {
    /// f_T(−1) = 0, the paper's Algorithm 1.
    Zero,
    /// f_T(−1) = the previously applied command.
    Previous,
}

/// Data of the MPC's optimal-control problem.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Formulation {
    /// Which of the study's cost functions.
    pub variant: Variant,
    /// N_p, the number of shooting intervals.
    pub prediction_horizon: usize,
    /// N_c ≤ N_p: inputs after N_c − 1 are held (move blocking).
    pub control_horizon: usize,
    /// Δt = 1/R_c, the length of one shooting interval in seconds.
    pub interval: f64,
    /// RK4 substeps per interval (h_s = Δt / substeps).
    pub substeps: usize,
    /// A non-uniform grid (acados' `time_steps`): the first interval Δt, every later one
    /// this long (s), so that a high control rate keeps the horizon's length; none: all Δt.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stage_interval: Option<f64>,
    /// Diagonal of Q (state error weight, 12).
    pub q: [f64; 12],
    /// Diagonal of R (thrust weight, 6).
    pub r: [f64; 6],
    /// γ₁, weight of the system-level power p(f_T, ν).
    pub gamma1: f64,
    /// γ₂: R_δ = γ₂ R.
    pub gamma2: f64,
    /// γ₃: Q_f = γ₃ Q.
    pub gamma3: f64,
    /// |x|, |y|, |z| ≤ this (m).
    pub position_bound: f64,
    /// |f_T,j| ≤ this (N).
    pub thrust_bound: f64,
    /// Lower bound of p(f_T, ν) (W).
    pub power_min: f64,
    /// Upper bound of p(f_T, ν) (W).
    pub power_max: f64,
    /// The power constraint on or off; `None` means the variant's default (on for EO-MPC1/3).
    #[serde(default)]
    pub power_constraint: Option<bool>,
    /// Terminal constraint.
    pub terminal: Terminal,
    /// Reference of Δf_T at k = 0.
    pub rate_reference: RateReference,
}

/// The most shooting intervals of a horizon, and of RK4 substeps per interval: the solver's
/// memory grows with the horizon and its work with both, so absurd values are refused rather
/// than allocated (the study uses 15 and 4).
pub const MAX_STAGES: usize = 1000;

/// An invalid formulation value.
#[derive(Clone, Debug, PartialEq)]
pub struct FormulationError {
    /// The field.
    pub field: &'static str,
    /// What is wrong with it.
    pub message: String,
}

impl fmt::Display for FormulationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}`: {}", self.field, self.message)
    }
}

impl std::error::Error for FormulationError {}

impl Formulation {
    /// The study's values (§6.3): N_p = 15, N_c = 5, Δt = 0.2 s with 4 RK4 substeps,
    /// Q = 1000·diag(4950, 4950, 4950, 55, 55, 4400, 55, …), R = 1.2·I, γ = (2, 2, 0.2),
    /// |pos| ≤ 45.25 m, |f| ≤ 800 N, p ∈ [−500, 500] W, no terminal equality, f_T(−1) = 0.
    pub fn paper(variant: Variant) -> Self {
        let mut q = [55_000.0; 12];
        q[0] = 4_950_000.0;
        q[1] = 4_950_000.0;
        q[2] = 4_950_000.0;
        q[5] = 4_400_000.0;
        Formulation {
            variant,
            prediction_horizon: 15,
            control_horizon: 5,
            interval: 0.2,
            substeps: 4,
            stage_interval: None,
            q,
            r: [1.2; 6],
            gamma1: 2.0,
            gamma2: 2.0,
            gamma3: 0.2,
            position_bound: 45.25,
            thrust_bound: 800.0,
            power_min: -500.0,
            power_max: 500.0,
            power_constraint: None,
            terminal: Terminal::None,
            rate_reference: RateReference::Zero,
        }
    }

    /// The length of shooting interval k (s): Δt for the first (and every one on a uniform
    /// grid), the stage interval for the others.
    pub fn interval_of(&self, k: usize) -> f64 {
        match self.stage_interval {
            Some(h) if k > 0 => h,
            _ => self.interval,
        }
    }

    /// The time of shooting node k from the start of the horizon (s).
    pub fn node_time(&self, k: usize) -> f64 {
        match (self.stage_interval, k) {
            (_, 0) => 0.0,
            (Some(h), k) => self.interval + (k - 1) as f64 * h,
            (None, k) => k as f64 * self.interval,
        }
    }

    /// The horizon's length Σ_k Δt_k (s).
    pub fn horizon_length(&self) -> f64 {
        self.node_time(self.prediction_horizon)
    }

    /// Whether the power constraint is on.
    pub fn has_power_constraint(&self) -> bool {
        self.power_constraint
            .unwrap_or(self.variant.has_power_constraint())
    }

    /// Check every value.
    pub fn validate(&self) -> Result<(), FormulationError> {
        let err = |field, message: String| Err(FormulationError { field, message });
        if !(1..=MAX_STAGES).contains(&self.prediction_horizon) {
            return err(
                "prediction_horizon",
                format!(
                    "must be in 1..={MAX_STAGES}, got {}",
                    self.prediction_horizon
                ),
            );
        }
        if self.control_horizon == 0 || self.control_horizon > self.prediction_horizon {
            return err(
                "control_horizon",
                format!(
                    "must be in 1..={} (the prediction horizon), got {}",
                    self.prediction_horizon, self.control_horizon
                ),
            );
        }
        if !(self.interval.is_finite() && self.interval > 0.0) {
            return err(
                "interval",
                format!("must be a positive time in seconds, got {}", self.interval),
            );
        }
        if let Some(h) = self.stage_interval {
            if !(h.is_finite() && h >= self.interval && h <= 60.0) {
                return err(
                    "stage_interval",
                    format!(
                        "must be at least the control period {} s and at most 60 s, got {h}",
                        self.interval
                    ),
                );
            }
        }
        if !(1..=MAX_STAGES).contains(&self.substeps) {
            return err(
                "substeps",
                format!("must be in 1..={MAX_STAGES}, got {}", self.substeps),
            );
        }
        for (field, vals) in [("q", &self.q[..]), ("r", &self.r[..])] {
            if let Some(v) = vals.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
                return err(field, format!("weights must be finite and ≥ 0, got {v}"));
            }
        }
        for (field, v) in [
            ("gamma1", self.gamma1),
            ("gamma2", self.gamma2),
            ("gamma3", self.gamma3),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return err(field, format!("must be finite and ≥ 0, got {v}"));
            }
        }
        for (field, v) in [
            ("position_bound", self.position_bound),
            ("thrust_bound", self.thrust_bound),
        ] {
            if !(v > 0.0) || v.is_nan() {
                return err(field, format!("must be > 0 (∞ allowed), got {v}"));
            }
        }
        if self.power_min.is_nan() || self.power_max.is_nan() || self.power_min >= self.power_max {
            return err(
                "power_max",
                format!(
                    "need power_min < power_max, got [{}, {}]",
                    self.power_min, self.power_max
                ),
            );
        }
        if self.r.iter().all(|v| *v == 0.0) && self.variant.has_power_cost() {
            return err(
                "r",
                "the bilinear power cost needs a positive thrust weight to stay bounded".into(),
            );
        }
        Ok(())
    }
}
