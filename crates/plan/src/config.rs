//! The planner's configuration (`configs/plan.toml`, embedded; overridable field by field):
//! the inspection limits, the time grid, the cost's smoothing and regularisation, the duration
//! search and the solver. Validated with errors that name the field.

use mpc::inspection::{InspectionLimits, PathCost};
use mpc::overrides::load_with_overrides;
use mpc::ConfigError;
use ocp::{HessianMode, Settings};
use serde::{Deserialize, Serialize};

/// The embedded default.
pub const PLAN_TOML: &str = include_str!("../../../configs/plan.toml");

/// Everything a plan is made from, but the path, the vehicle and the sea.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanConfig {
    /// What the inspection allows.
    pub inspection: InspectionLimits,
    /// The time grid.
    pub grid: GridConfig,
    /// The cost's smoothing and regularisation.
    pub cost: PathCost,
    /// The search of the mission's duration.
    pub search: SearchConfig,
    /// The interior-point solver.
    pub solver: SolverConfig,
}

/// The time grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridConfig {
    /// The stages' length at the time budget (s); N = ⌈T_budget / stage_s⌉ stages.
    pub stage_s: f64,
    /// RK4 substeps per stage.
    pub substeps: usize,
}

/// The search of the mission's duration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SearchConfig {
    /// The search runs on stages this many times longer (1: at full resolution).
    pub coarse_factor: usize,
    /// It stops when the bracket of T is this narrow (s).
    pub time_tolerance_s: f64,
    /// Its lower end T_min is this fraction of the path's length at the speed cap: below
    /// L / v_max, since the corridor lets the vehicle cut the path's corners.
    pub shortest_fraction: f64,
    /// A duration below the budget is looked for only if E 0.5 s inside the budget is lower
    /// by more than this fraction (1: never; the plan takes the whole budget).
    pub min_gain: f64,
    /// Iteration limit of the search's warm-started solves (its first, cold one has the
    /// solver's): a duration whose solve stops here counts as infeasible.
    pub max_iter: usize,
}

/// Solver options.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverConfig {
    /// Convergence tolerance (IPOPT's `tol`).
    pub tol: f64,
    /// Iteration limit of one solve.
    pub max_iter: usize,
    /// Exact dynamics Hessian or Gauss–Newton.
    pub hessian: HessianMode,
    /// Print the solver's iteration log to standard error.
    #[serde(default)]
    pub verbose: bool,
    /// The barrier parameter a solve from a primal guess starts at.
    #[serde(default = "default_mu_warm")]
    pub mu_warm: f64,
    /// The barrier parameter a cold solve starts at (IPOPT's `mu_init`).
    #[serde(default = "default_mu_init")]
    pub mu_init: f64,
    /// The NLP holds each thrust as f / this (N) ([`mpc::inspection::PathNlp::set_thrust_unit`]).
    #[serde(default = "default_thrust_unit")]
    pub thrust_unit_n: f64,
}

fn default_thrust_unit() -> f64 {
    100.0
}

fn default_mu_init() -> f64 {
    0.1
}

fn default_mu_warm() -> f64 {
    1e-2
}

impl Default for PlanConfig {
    fn default() -> Self {
        Self::from_toml_str(PLAN_TOML, "configs/plan.toml")
            .expect("the embedded plan config is valid")
    }
}

impl PlanConfig {
    /// Parse and validate TOML.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Self, ConfigError> {
        Self::with_overrides(text, source, &[])
    }

    /// Parse, apply `key=value` overrides, validate.
    pub fn with_overrides(
        text: &str,
        source: &str,
        overrides: &[String],
    ) -> Result<Self, ConfigError> {
        load_with_overrides(text, source, overrides, PlanConfig::validate)
    }

    /// Check every value; the error names the field.
    pub fn validate(&self) -> Result<(), (String, String)> {
        self.inspection.validate()?;
        let bad = |f: &str, m: String| Err((f.to_string(), m));
        if !(self.grid.stage_s.is_finite() && self.grid.stage_s > 0.0 && self.grid.stage_s <= 5.0) {
            return bad(
                "grid.stage_s",
                format!("must be in (0, 5] s, got {}", self.grid.stage_s),
            );
        }
        if !(1..=32).contains(&self.grid.substeps) {
            return bad(
                "grid.substeps",
                format!("must be 1 to 32, got {}", self.grid.substeps),
            );
        }
        self.cost.validate()?;
        if !(1..=20).contains(&self.search.coarse_factor) {
            return bad(
                "search.coarse_factor",
                format!("must be 1 to 20, got {}", self.search.coarse_factor),
            );
        }
        let fraction = self.search.shortest_fraction;
        if !(fraction.is_finite() && fraction > 0.0 && fraction <= 1.0) {
            return bad(
                "search.shortest_fraction",
                format!("must be in (0, 1], got {fraction}"),
            );
        }
        let gain = self.search.min_gain;
        if !(gain.is_finite() && (0.0..=1.0).contains(&gain)) {
            return bad("search.min_gain", format!("must be in [0, 1], got {gain}"));
        }
        if self.search.max_iter == 0 {
            return bad("search.max_iter", "must be at least 1".into());
        }
        if !(self.search.time_tolerance_s.is_finite() && self.search.time_tolerance_s > 0.0) {
            return bad(
                "search.time_tolerance_s",
                format!("must be positive, got {}", self.search.time_tolerance_s),
            );
        }
        if !(self.solver.tol.is_finite() && self.solver.tol > 0.0) {
            return bad(
                "solver.tol",
                format!("must be > 0, got {}", self.solver.tol),
            );
        }
        let unit = self.solver.thrust_unit_n;
        if !(unit.is_finite() && unit > 0.0) {
            return bad(
                "solver.thrust_unit_n",
                format!("must be positive, got {unit}"),
            );
        }
        if self.solver.max_iter == 0 {
            return bad("solver.max_iter", "must be at least 1".into());
        }
        Ok(())
    }

    /// The solver settings of one solve.
    pub fn settings(&self) -> Settings {
        Settings {
            tol: self.solver.tol,
            max_iter: self.solver.max_iter,
            hessian: self.solver.hessian,
            verbose: self.solver.verbose,
            mu_warm: self.solver.mu_warm,
            mu_init: self.solver.mu_init,
            ..Settings::default()
        }
    }
}
