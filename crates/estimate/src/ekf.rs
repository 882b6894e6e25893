//! The extended Kalman filter on z = (ζ, v_c, b): predicted with the process model over the
//! time since the last measurement and the thrust commanded in between, corrected with the
//! measured pose and body twist one component at a time (a non-finite component, a dropped
//! or corrupted reading, is skipped and counted). Disturbances the configuration leaves out
//! keep zero value and zero variance, so they never move. No allocation per step.

use uuv::{Model, NU, NX};

use crate::augmented::{ProcessModel, Transition, BIAS, CURRENT, NZ};
use crate::config::EstimatorConfig;
use crate::detect::disturbance_rank;
use crate::error::EstimatorError;

/// Longest prediction step (s) before the filter starts again from the measurement.
pub const MAX_GAP_S: f64 = 10.0;
/// Longest RK4 substep of a prediction (s).
const MAX_SUBSTEP_S: f64 = 0.1;

/// What the filter knows after a measurement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// ζ̂ (the state to plan from when `filtered_state`).
    pub state: [f64; NX],
    /// v̂_c in {I} (m/s); zero where not estimated.
    pub current_world: [f64; 3],
    /// Its standard deviations (m/s).
    pub current_std: [f64; 3],
    /// b̂ (body frame; N, N m); zero where not estimated.
    pub bias: [f64; 6],
    /// Its standard deviations.
    pub bias_std: [f64; 6],
    /// Measurement components skipped so far because they were not finite.
    pub skipped_components: u64,
}

/// The filter.
#[derive(Clone, Debug)]
pub struct Ekf {
    process: ProcessModel,
    /// Which components of z the filter moves.
    active: [bool; NZ],
    /// Process noise spectral densities (variance per second).
    q: [f64; NZ],
    /// Measurement variances.
    r: [f64; NX],
    /// Initial variances.
    p0: [f64; NZ],
    substeps: usize,
    z: [f64; NZ],
    p: Transition,
    last_t: Option<f64>,
    skipped: u64,
}

fn wrap(a: f64) -> f64 {
    let d = (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU);
    d - std::f64::consts::PI
}

impl Ekf {
    /// A filter for a controllers' model: the configuration validated and the disturbance
    /// model checked for detectability.
    pub fn new(config: &EstimatorConfig, model: Model) -> Result<Self, EstimatorError> {
        config
            .validate()
            .map_err(|(field, message)| EstimatorError::Config { field, message })?;
        let process = ProcessModel::new(model);
        let mut active = [false; NZ];
        active[..NX].iter_mut().for_each(|a| *a = true);
        for i in 0..3 {
            active[CURRENT + i] = config.current.includes(i);
        }
        for d in &config.bias {
            active[BIAS + d.index()] = true;
        }
        let disturbances: Vec<usize> = (NX..NZ).filter(|&i| active[i]).collect();
        let (rank, _) = disturbance_rank(&process, &disturbances);
        if rank < disturbances.len() {
            return Err(EstimatorError::NotDetectable {
                disturbances: disturbances.iter().map(|&i| name(i)).collect(),
                rank,
            });
        }
        let pn = &config.process;
        let m = &config.measurement;
        let per_component = |i: usize, s: [f64; 4]| match i {
            0..=2 => s[0],
            3..=5 => s[1],
            6..=8 => s[2],
            _ => s[3],
        };
        let state_q = [
            pn.position,
            pn.angle,
            pn.linear_velocity,
            pn.angular_velocity,
        ];
        let meas = [m.position, m.angle, m.linear_velocity, m.angular_velocity];
        let mut q = [0.0; NZ];
        let mut p0 = [0.0; NZ];
        for i in 0..NZ {
            let (qi, pi) = match i {
                0..NX => (per_component(i, state_q), per_component(i, meas)),
                _ if i < BIAS => (pn.current, config.initial.current),
                _ if i < BIAS + 3 => (pn.force, config.initial.force),
                _ => (pn.moment, config.initial.moment),
            };
            if active[i] {
                q[i] = qi * qi;
                p0[i] = pi * pi;
            }
        }
        let r = core::array::from_fn(|i| per_component(i, meas).powi(2));
        Ok(Ekf {
            process,
            active,
            q,
            r,
            p0,
            substeps: config.substeps,
            z: [0.0; NZ],
            p: Transition::zeros(),
            last_t: None,
            skipped: 0,
        })
    }

    /// The process model.
    pub fn process(&self) -> &ProcessModel {
        &self.process
    }

    /// Forget everything: the next measurement starts the filter again.
    pub fn reset(&mut self) {
        self.last_t = None;
        self.skipped = 0;
    }

    /// Take the measurement `measured` at `t` (s); `applied` is the thrust commanded since the
    /// previous measurement (N). Returns the estimate after the correction.
    pub fn step(&mut self, measured: &[f64; NX], t: f64, applied: &[f64; NU]) -> Estimate {
        let gap = self.last_t.map(|t0| t - t0);
        match gap {
            Some(dt) if dt.is_finite() && dt > 0.0 && dt <= MAX_GAP_S => self.predict(applied, dt),
            Some(dt) if dt.is_finite() && dt == 0.0 => {}
            _ => self.start(measured),
        }
        if t.is_finite() {
            self.last_t = Some(t);
        }
        self.correct(measured);
        if !self.z.iter().all(|v| v.is_finite()) {
            self.start(measured);
        }
        self.estimate()
    }

    /// z from the measurement (zero where it is not finite), disturbances zero.
    fn start(&mut self, measured: &[f64; NX]) {
        self.z = [0.0; NZ];
        for i in 0..NX {
            if measured[i].is_finite() {
                self.z[i] = measured[i];
            }
        }
        self.p = Transition::from_diagonal(&self.p0.into());
    }

    fn predict(&mut self, applied: &[f64; NU], dt: f64) {
        let thrust = applied.map(|f| if f.is_finite() { f } else { 0.0 });
        let n = self.substeps.max((dt / MAX_SUBSTEP_S).ceil() as usize);
        let (z, f) = self.process.transition_jacobian(&self.z, &thrust, dt, n);
        self.z = z;
        for i in 0..NZ {
            if !self.active[i] {
                self.z[i] = 0.0;
            }
        }
        // P⁺ = F P Fᵀ + Q dt
        self.p = f * self.p * f.transpose();
        for i in 0..NZ {
            self.p[(i, i)] += self.q[i] * dt;
        }
    }

    /// Scalar updates with each finite measured component; angle innovations wrapped to ±π.
    fn correct(&mut self, measured: &[f64; NX]) {
        for i in 0..NX {
            let y = measured[i];
            if !y.is_finite() {
                self.skipped += 1;
                continue;
            }
            let innovation = if (3..6).contains(&i) {
                wrap(y - self.z[i])
            } else {
                y - self.z[i]
            };
            let s = self.p[(i, i)] + self.r[i];
            let gain = self.p.column(i) / s;
            for j in 0..NZ {
                self.z[j] += gain[j] * innovation;
            }
            // P ← P − K P_i· (rank one, kept symmetric)
            let row = self.p.row(i).into_owned();
            self.p -= gain * row;
            self.p = (self.p + self.p.transpose()) * 0.5;
        }
    }

    /// The current estimate.
    pub fn estimate(&self) -> Estimate {
        let std = |i: usize| self.p[(i, i)].max(0.0).sqrt();
        Estimate {
            state: core::array::from_fn(|i| self.z[i]),
            current_world: core::array::from_fn(|i| self.z[CURRENT + i]),
            current_std: core::array::from_fn(|i| std(CURRENT + i)),
            bias: core::array::from_fn(|i| self.z[BIAS + i]),
            bias_std: core::array::from_fn(|i| std(BIAS + i)),
            skipped_components: self.skipped,
        }
    }
}

/// The configuration's name of disturbance component `i` of z.
fn name(i: usize) -> String {
    const NAMES: [&str; 9] = [
        "current x",
        "current y",
        "current z",
        "surge",
        "sway",
        "heave",
        "roll",
        "pitch",
        "yaw",
    ];
    NAMES[i - NX].to_string()
}
