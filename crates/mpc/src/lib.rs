//! The MPC controllers of the study (CO-MPC1, EO-MPC1/2/3) built on the `ocp` solver and a
//! `uuv` controller model.
#![deny(missing_docs)]
#![allow(clippy::needless_range_loop)]
// `!(v > 0.0)` also rejects NaN, which is the point of those checks.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bench;
pub mod bench_path;
pub mod case;
pub mod config;
pub mod controller;
pub mod formulation;
pub mod inspection;
mod interval_cache;
pub mod mpc_solver;
pub mod nlp;
pub mod overrides;
pub mod path_follower;
pub mod reference;
pub mod sea;
pub mod toml_fields;
pub mod variant;

pub use case::{solve_case, CaseConfig, CaseResult, SolveCase};
pub use config::{
    ConfigError, ControllerConfig, Fallback, ReferenceMode, DEADLINE_MARGIN, PAPER_CONFIGS,
};
pub use controller::{Command, CommandSource, Controller, Diagnostics, FailureAction, StepStatus};
pub use formulation::{Formulation, FormulationError, RateReference, Terminal};
pub use mpc_solver::{MpcError, MpcSolver, WarmStart};
pub use nlp::MpcNlp;
pub use path_follower::{PathFollower, PathFollowerConfig};
pub use reference::{Hold, ReferenceSource, Target};
/// The vehicle's dimensions, re-exported for the controllers' users.
pub use uuv::{NU, NX};
pub use variant::{UnknownVariant, Variant};
