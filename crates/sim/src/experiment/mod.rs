//! The experiment layer: a set of runs (controller × scenario) executed in parallel, each
//! result as data (its spec, log, metrics). `eompc reproduce` is its first user (the study's
//! matrix, [`ScenarioSet`]); fault campaigns are its second.

pub mod campaign;
mod matrix;
mod pool;

pub use matrix::{ScenarioSet, SetError, STUDY_SET};
pub use pool::{run_all, run_each, run_one};

use std::fmt;

use mpc::inspection::Plan;
use mpc::{ControllerConfig, PathFollowerConfig, Variant};

/// The path follower's name in logs and reports.
pub const EO_PF: &str = "eo-pf";

use crate::closed_loop::{Log, Metrics, RunError};
use crate::scenario::Scenario;

/// Who controls a run.
#[derive(Clone, Debug, PartialEq)]
pub enum ControllerSpec {
    /// All thrusters off.
    Idle,
    /// An MPC controller with this configuration.
    Mpc(Box<ControllerConfig>),
    /// EO-PF, the energy-optimal path follower, along the scenario's path.
    PathFollower(Box<FollowerSpec>),
}

/// EO-PF's configuration and the plan that guides it (none: its own schedule at the cap).
#[derive(Clone, Debug, PartialEq)]
pub struct FollowerSpec {
    /// The configuration.
    pub config: PathFollowerConfig,
    /// The plan.
    pub plan: Option<Plan>,
}

impl ControllerSpec {
    /// The variant, if an MPC.
    pub fn variant(&self) -> Option<Variant> {
        match self {
            ControllerSpec::Idle | ControllerSpec::PathFollower(_) => None,
            ControllerSpec::Mpc(c) => Some(c.variant),
        }
    }

    /// The name in logs: `idle`, the variant's slug, or `eo-pf`.
    pub fn name(&self) -> &'static str {
        match self {
            ControllerSpec::PathFollower(_) => EO_PF,
            _ => self.variant().map_or("idle", |v| v.slug()),
        }
    }
}

/// One run of an experiment.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSpec {
    /// Its folder name, unique in the experiment, e.g. `eo-mpc1-current-0.5`.
    pub name: String,
    /// Who controls.
    pub controller: ControllerSpec,
    /// The world.
    pub scenario: Scenario,
}

impl RunSpec {
    /// The control steps the run will take, if its scenario is valid and its reference loads.
    pub fn planned_steps(&self) -> Option<usize> {
        let world = crate::closed_loop::World::new(&self.scenario).ok()?;
        let dt = match &self.controller {
            ControllerSpec::Idle => 1.0 / self.scenario.idle_rate_hz,
            ControllerSpec::Mpc(c) => c.interval(),
            ControllerSpec::PathFollower(f) => f.config.horizon.stage_s,
        };
        Some((world.duration() / dt).round().max(1.0) as usize)
    }
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct RunResult {
    /// What was run.
    pub spec: RunSpec,
    /// Its log.
    pub log: Log,
    /// Its metrics (a function of the log).
    pub metrics: Metrics,
    /// Wall time of the run (s).
    pub wall_s: f64,
}

impl RunResult {
    /// The controller's variant (none for an idle run).
    pub fn variant(&self) -> Option<Variant> {
        self.spec.controller.variant()
    }

    /// The controller's configuration (none for an idle run).
    pub fn controller_config(&self) -> Option<&ControllerConfig> {
        match &self.spec.controller {
            ControllerSpec::Idle | ControllerSpec::PathFollower(_) => None,
            ControllerSpec::Mpc(c) => Some(c),
        }
    }

    /// The current speed of its scenario (m/s).
    pub fn current_mps(&self) -> f64 {
        self.spec.scenario.current.speed_mps
    }
}

/// Why a run of an experiment did not finish.
#[derive(Clone, Debug, PartialEq)]
pub enum ExperimentError {
    /// The controller could not be built.
    Controller {
        /// The run.
        run: String,
        /// Why.
        message: String,
    },
    /// The run stopped.
    Run {
        /// The run.
        run: String,
        /// Why.
        error: RunError,
    },
    /// The run panicked (a bug; the other runs went on).
    Panicked {
        /// The run.
        run: String,
        /// The panic's message.
        message: String,
    },
}

impl fmt::Display for ExperimentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExperimentError::Controller { run, message } => write!(f, "{run}: {message}"),
            ExperimentError::Run { run, error } => write!(f, "{run}: {error}"),
            ExperimentError::Panicked { run, message } => write!(f, "{run}: panicked: {message}"),
        }
    }
}

impl std::error::Error for ExperimentError {}
