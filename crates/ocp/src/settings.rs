//! Solver settings: one plain struct with documented defaults, validated before use.

use serde::{Deserialize, Serialize};
use std::fmt;

/// How the dynamics enter the Hessian of the Lagrangian.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum HessianMode {
    /// Σ π ∇²F from [`OcpProblem::add_dynamics_hessian`](crate::OcpProblem::add_dynamics_hessian).
    Exact,
    /// Drop the dynamics' second derivatives (Gauss–Newton style).
    GaussNewton,
}

/// Settings of the interior-point solver. Defaults follow IPOPT where it has one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Tolerance on the scaled optimality error (IPOPT's `tol`).
    pub tol: f64,
    /// Tolerance on the unscaled constraint violation (IPOPT's `constr_viol_tol`).
    pub constr_viol_tol: f64,
    /// Tolerance on the unscaled dual infeasibility (IPOPT's `dual_inf_tol`).
    pub dual_inf_tol: f64,
    /// Tolerance on the unscaled complementarity (IPOPT's `compl_inf_tol`).
    pub compl_inf_tol: f64,
    /// Reduced-accuracy tolerance: stopping there gives `AcceptableSolved`.
    pub acceptable_tol: f64,
    /// Maximum number of interior-point iterations.
    pub max_iter: usize,
    /// Maximum wall time of one solve in seconds (∞ for none).
    pub max_time: f64,
    /// How the dynamics enter the Hessian.
    pub hessian: HessianMode,
    /// Initial barrier parameter for a cold start.
    pub mu_init: f64,
    /// Initial barrier parameter when warm-started with duals.
    pub mu_warm: f64,
    /// Smallest barrier parameter.
    pub mu_min: f64,
    /// Objective scaling: gradients above this (∞-norm) are scaled down to it (IPOPT: 100).
    pub obj_scaling_max_gradient: f64,
    /// One Newton step per call (real-time iteration), at barrier `mu_rti`.
    pub real_time_iteration: bool,
    /// Barrier parameter of the real-time iteration.
    pub mu_rti: f64,
    /// Minimal distance of the initial point to its bounds, relative (IPOPT's `bound_push`).
    pub bound_push: f64,
    /// The bound push of warm starts (smaller: the previous solution's active bounds stay
    /// nearly active).
    pub warm_bound_push: f64,
    /// Print one line per iteration to standard error.
    pub verbose: bool,
    /// Threads that evaluate the stages' dynamics derivatives: 1, or 2 to give half of the
    /// stages to a helper thread (for problems that allow it, [`crate::OcpProblem::as_sync`]).
    pub stage_threads: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            tol: 1e-8,
            constr_viol_tol: 1e-6,
            dual_inf_tol: 1.0,
            compl_inf_tol: 1e-4,
            acceptable_tol: 1e-6,
            max_iter: 200,
            max_time: f64::INFINITY,
            hessian: HessianMode::Exact,
            mu_init: 0.1,
            mu_warm: 1e-4,
            mu_min: 1e-11,
            obj_scaling_max_gradient: 100.0,
            real_time_iteration: false,
            mu_rti: 1e-6,
            bound_push: 1e-2,
            warm_bound_push: 1e-5,
            verbose: false,
            stage_threads: 1,
        }
    }
}

/// A setting that is out of its valid range.
#[derive(Clone, Debug, PartialEq)]
pub struct SettingsError {
    /// The field.
    pub field: &'static str,
    /// Its value, as given.
    pub value: String,
    /// What it must be.
    pub requirement: &'static str,
}

impl fmt::Display for SettingsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "setting `{}` = {} is invalid: it must be {}",
            self.field, self.value, self.requirement
        )
    }
}

impl std::error::Error for SettingsError {}

impl Settings {
    /// Check every field; the first invalid one is reported.
    pub fn validate(&self) -> Result<(), SettingsError> {
        let positive = [
            ("tol", self.tol),
            ("constr_viol_tol", self.constr_viol_tol),
            ("dual_inf_tol", self.dual_inf_tol),
            ("compl_inf_tol", self.compl_inf_tol),
            ("acceptable_tol", self.acceptable_tol),
            ("mu_init", self.mu_init),
            ("mu_warm", self.mu_warm),
            ("mu_min", self.mu_min),
            ("obj_scaling_max_gradient", self.obj_scaling_max_gradient),
            ("mu_rti", self.mu_rti),
            ("bound_push", self.bound_push),
            ("warm_bound_push", self.warm_bound_push),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(SettingsError {
                    field,
                    value: value.to_string(),
                    requirement: "finite and > 0",
                });
            }
        }
        if !(1..=2).contains(&self.stage_threads) {
            return Err(SettingsError {
                field: "stage_threads",
                value: self.stage_threads.to_string(),
                requirement: "1 or 2",
            });
        }
        if self.max_iter == 0 {
            return Err(SettingsError {
                field: "max_iter",
                value: "0".into(),
                requirement: "at least 1",
            });
        }
        if !(self.max_time > 0.0) {
            return Err(SettingsError {
                field: "max_time",
                value: self.max_time.to_string(),
                requirement: "> 0 (or infinite)",
            });
        }
        if self.acceptable_tol < self.tol {
            return Err(SettingsError {
                field: "acceptable_tol",
                value: self.acceptable_tol.to_string(),
                requirement: "at least `tol`",
            });
        }
        if self.warm_bound_push >= 0.5 {
            return Err(SettingsError {
                field: "warm_bound_push",
                value: self.warm_bound_push.to_string(),
                requirement: "< 0.5",
            });
        }
        if self.bound_push >= 0.5 {
            return Err(SettingsError {
                field: "bound_push",
                value: self.bound_push.to_string(),
                requirement: "< 0.5",
            });
        }
        Ok(())
    }

    /// Start a builder from the defaults.
    pub fn builder() -> SettingsBuilder {
        SettingsBuilder(Settings::default())
    }
}

/// Builder of [`Settings`]: `Settings::builder().tol(1e-6).max_iter(50).build()?`.
#[derive(Clone, Debug)]
pub struct SettingsBuilder(Settings);

macro_rules! setters {
    ($($name:ident: $ty:ty),* $(,)?) => {
        impl SettingsBuilder {
            $(
                #[doc = concat!("Set `", stringify!($name), "`.")]
                pub fn $name(mut self, value: $ty) -> Self {
                    self.0.$name = value;
                    self
                }
            )*
        }
    };
}

setters!(
    tol: f64, constr_viol_tol: f64, dual_inf_tol: f64, compl_inf_tol: f64, acceptable_tol: f64,
    max_iter: usize, max_time: f64, hessian: HessianMode, mu_init: f64, mu_warm: f64, mu_min: f64,
    obj_scaling_max_gradient: f64,
    real_time_iteration: bool, mu_rti: f64, bound_push: f64, warm_bound_push: f64, verbose: bool,
    stage_threads: usize,
);

impl SettingsBuilder {
    /// Validate and return the settings.
    pub fn build(self) -> Result<Settings, SettingsError> {
        self.0.validate()?;
        Ok(self.0)
    }
}
