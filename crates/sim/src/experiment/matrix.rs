//! A set of scenarios from TOML (`configs/scenarios/study.toml`): controllers × currents on one
//! base scenario, expanded into the runs of an experiment.

use std::fmt;

use mpc::{ControllerConfig, Variant};
use serde::Deserialize;

use super::{ControllerSpec, RunSpec};
use crate::scenario::{Scenario, ScenarioError};

/// The study's experiment (paper §6): 4 controllers × 3 currents on the Blue Endeavour preset.
pub const STUDY_SET: &str = include_str!("../../../../configs/scenarios/study.toml");

/// Controllers × currents on one base scenario.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSet {
    /// A word for reports.
    pub name: String,
    /// What the set is, in a line.
    pub description: String,
    /// The controllers, each run at every current.
    pub controllers: Vec<Variant>,
    /// Current speeds (m/s), in the base scenario's direction.
    pub currents_mps: Vec<f64>,
    /// The base scenario.
    pub scenario: Scenario,
}

/// A spec file that makes no sense (a scenario set, a campaign).
#[derive(Clone, Debug, PartialEq)]
pub struct SetError {
    /// Where the set came from.
    pub source: String,
    /// The field, if known.
    pub field: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.field {
            Some(field) => write!(f, "{}: `{field}`: {}", self.source, self.message),
            None => write!(f, "{}: {}", self.source, self.message),
        }
    }
}

impl std::error::Error for SetError {}

impl ScenarioSet {
    /// Parse and validate a set's text; `source` names it in errors.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Self, SetError> {
        let err = |field: Option<String>, message: String| SetError {
            source: source.into(),
            field,
            message,
        };
        let set: ScenarioSet = mpc::toml_fields::from_str(text)
            .map_err(|e| err(e.field.clone(), e.message_at_line()))?;
        set.scenario
            .validate()
            .map_err(|ScenarioError { field, message }| {
                err(Some(format!("scenario.{field}")), message)
            })?;
        set.check()
            .map_err(|(field, message)| err(Some(field), message))?;
        Ok(set)
    }

    /// The embedded study set.
    pub fn study() -> Self {
        Self::from_toml_str(STUDY_SET, "configs/scenarios/study.toml")
            .expect("the embedded study set is valid")
    }

    /// Check the lists; the error names the field.
    pub fn check(&self) -> Result<(), (String, String)> {
        if self.controllers.is_empty() {
            return Err(("controllers".into(), "names no controller".into()));
        }
        if self.currents_mps.is_empty() {
            return Err(("currents_mps".into(), "names no current".into()));
        }
        if let Some(c) = self
            .currents_mps
            .iter()
            .find(|c| !(c.is_finite() && **c >= 0.0))
        {
            return Err((
                "currents_mps".into(),
                format!("each speed must be ≥ 0 m/s, got {c}"),
            ));
        }
        Ok(())
    }

    /// The runs, controller-major: every controller at every current, its configuration from
    /// `config_of` (the embedded one with the user's overrides, say).
    pub fn runs<E>(
        &self,
        config_of: impl Fn(Variant) -> Result<ControllerConfig, E>,
    ) -> Result<Vec<RunSpec>, E> {
        let mut runs = Vec::new();
        for &variant in &self.controllers {
            let config = config_of(variant)?;
            for &speed in &self.currents_mps {
                let mut scenario = self.scenario.clone();
                scenario.current.speed_mps = speed;
                runs.push(RunSpec {
                    name: format!("{}-current-{speed:.1}", variant.slug()),
                    controller: ControllerSpec::Mpc(Box::new(config.clone())),
                    scenario,
                });
            }
        }
        Ok(runs)
    }
}
