//! What a controller knows of the sea: its estimator (if `[estimator] enabled`), run on each
//! measurement, and a current it may be told (the node's `eompc/current`); and what the step
//! plans with — the filtered state and the disturbance's equivalent thrust for the model's
//! prediction. Shared by the study's controllers and EO-PF.

use estimate::{Ekf, EquivalentThrust, Estimate, EstimatorConfig, EstimatorError};
use uuv::{Model, NU, NX};

use crate::mpc_solver::MpcError;

/// What a step plans with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    /// The state to plan from: the filter's ζ̂, or the measurement.
    pub state: [f64; NX],
    /// The thrust the model adds to f_T for the estimated disturbance (N).
    pub disturbance_thrust: [f64; NU],
    /// The estimate (the known current in place of the filter's, if one was given).
    pub estimate: Estimate,
}

/// The estimator of a controller, a known current, and the constants to use them.
#[derive(Clone, Debug)]
pub struct Sea {
    ekf: Option<Ekf>,
    equivalent: EquivalentThrust,
    filtered_state: bool,
    input_target: bool,
    known_current: Option<[f64; 3]>,
    latest: Option<Estimate>,
}

fn setup(e: EstimatorError) -> MpcError {
    match e {
        EstimatorError::Config { field, message } => MpcError::Config(field, message),
        other => MpcError::Config("estimator".into(), other.to_string()),
    }
}

impl Sea {
    /// The estimator a configuration asks for (none when disabled).
    pub fn new(config: &EstimatorConfig, model: &Model) -> Result<Option<Sea>, MpcError> {
        if !config.enabled {
            return Ok(None);
        }
        Ok(Some(Sea {
            ekf: Some(Ekf::new(config, model.clone()).map_err(setup)?),
            equivalent: EquivalentThrust::new(model).map_err(setup)?,
            filtered_state: config.filtered_state,
            input_target: config.input_target,
            known_current: None,
            latest: None,
        }))
    }

    /// No estimator, only a current the controller is told (planned from the measurement,
    /// with the offset-free thrust target as the estimator's default).
    pub fn told(model: &Model, current: [f64; 3]) -> Result<Sea, MpcError> {
        Ok(Sea {
            ekf: None,
            equivalent: EquivalentThrust::new(model).map_err(setup)?,
            filtered_state: false,
            input_target: EstimatorConfig::default().input_target,
            known_current: Some(current),
            latest: None,
        })
    }

    /// Use `current` (world frame, m/s) in place of the filter's estimate from now on; none:
    /// back to the estimate (or still water without an estimator).
    pub fn set_known_current(&mut self, current: Option<[f64; 3]>) {
        self.known_current = current.filter(|c| c.iter().all(|v| v.is_finite()));
    }

    /// Take the measurement at `t` (s), with `applied` the thrust commanded since the last.
    pub fn observe(&mut self, measured: &[f64; NX], t: f64, applied: &[f64; NU]) -> Observation {
        let mut estimate = match &mut self.ekf {
            Some(ekf) => ekf.step(measured, t, applied),
            None => Estimate {
                state: *measured,
                current_world: [0.0; 3],
                current_std: [0.0; 3],
                bias: [0.0; 6],
                bias_std: [0.0; 6],
                skipped_components: 0,
            },
        };
        if let Some(c) = self.known_current {
            estimate.current_world = c;
            estimate.current_std = [0.0; 3];
        }
        self.latest = Some(estimate);
        let state = if self.filtered_state && self.ekf.is_some() {
            estimate.state
        } else {
            *measured
        };
        Observation {
            state,
            disturbance_thrust: self.equivalent.of(&estimate),
            estimate,
        }
    }

    /// The thrust that holds `target` in the estimated sea (none unless `input_target` and
    /// after an observation).
    pub fn holding_thrust(&self, target: &[f64; NX]) -> Option<[f64; NU]> {
        let estimate = self.latest.filter(|_| self.input_target)?;
        Some(self.equivalent.holding(&estimate, target))
    }

    /// The bias's share of the disturbance thrust for `estimate` (N), for a model that
    /// predicts with the estimated current itself.
    pub fn bias_thrust(&self, estimate: &Estimate) -> [f64; NU] {
        self.equivalent.of_bias(estimate)
    }

    /// The estimate of the last observation.
    pub fn latest(&self) -> Option<Estimate> {
        self.latest
    }

    /// Forget the run (a known current stays known).
    pub fn reset(&mut self) {
        if let Some(ekf) = &mut self.ekf {
            ekf.reset();
        }
        self.latest = None;
    }
}

/// The thrust a model integrates: f plus the disturbance's equivalent, if any (the NLPs'
/// dynamics; their costs and constraints keep f).
pub(crate) fn with_disturbance(f: &[f64; NU], disturbance: Option<&[f64; NU]>) -> [f64; NU] {
    match disturbance {
        None => *f,
        Some(d) => core::array::from_fn(|j| f[j] + d[j]),
    }
}
