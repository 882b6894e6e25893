//! What a controller knows of the sea: its estimator (if `[estimator] enabled`), run on each
//! measurement, and what the step plans with — the filtered state and the disturbance's
//! equivalent thrust for the model's prediction. Shared by the study's controllers and EO-PF.

use estimate::{Ekf, EquivalentThrust, Estimate, EstimatorConfig};
use uuv::{Model, NU, NX};

use crate::mpc_solver::MpcError;

/// What a step plans with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    /// The state to plan from: the filter's ζ̂, or the measurement.
    pub state: [f64; NX],
    /// The thrust the model adds to f_T for the estimated disturbance (N).
    pub disturbance_thrust: [f64; NU],
    /// The filter's estimate.
    pub estimate: Estimate,
}

/// The estimator of a controller and the constants to use its estimate.
#[derive(Clone, Debug)]
pub struct Sea {
    ekf: Ekf,
    equivalent: EquivalentThrust,
    filtered_state: bool,
    input_target: bool,
    latest: Option<Estimate>,
}

impl Sea {
    /// The estimator a configuration asks for (none when disabled).
    pub fn new(config: &EstimatorConfig, model: &Model) -> Result<Option<Sea>, MpcError> {
        if !config.enabled {
            return Ok(None);
        }
        let setup = |e: estimate::EstimatorError| match e {
            estimate::EstimatorError::Config { field, message } => MpcError::Config(field, message),
            other => MpcError::Config("estimator".into(), other.to_string()),
        };
        Ok(Some(Sea {
            ekf: Ekf::new(config, model.clone()).map_err(setup)?,
            equivalent: EquivalentThrust::new(model).map_err(setup)?,
            filtered_state: config.filtered_state,
            input_target: config.input_target,
            latest: None,
        }))
    }

    /// Take the measurement at `t` (s), with `applied` the thrust commanded since the last.
    pub fn observe(&mut self, measured: &[f64; NX], t: f64, applied: &[f64; NU]) -> Observation {
        let estimate = self.ekf.step(measured, t, applied);
        self.latest = Some(estimate);
        let state = if self.filtered_state {
            estimate.state
        } else {
            *measured
        };
        Observation {
            state,
            disturbance_thrust: self.equivalent.of(self.ekf.process().model(), &estimate),
            estimate,
        }
    }

    /// The thrust that holds `target` in the estimated sea (none unless `input_target` and
    /// after an observation).
    pub fn holding_thrust(&self, target: &[f64; NX]) -> Option<[f64; NU]> {
        let estimate = self.latest.filter(|_| self.input_target)?;
        Some(
            self.equivalent
                .holding(self.ekf.process().model(), &estimate, target),
        )
    }

    /// The estimate of the last observation.
    pub fn latest(&self) -> Option<Estimate> {
        self.latest
    }

    /// Forget the run.
    pub fn reset(&mut self) {
        self.ekf.reset();
        self.latest = None;
    }
}
