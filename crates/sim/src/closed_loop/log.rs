//! The log of a closed-loop run: who controlled, in which scenario, one row per control step,
//! and the plant's state at the end. Every policy writes the same log; the metrics are a
//! function of it ([`crate::closed_loop::Metrics::of`]).

use mpc::{CommandSource, FailureAction, StepStatus};
use serde::Serialize;
use uuv::power::PowerModel;

use crate::faults::Measurement;
use crate::scenario::Scenario;

/// A whole run.
#[derive(Clone, Debug)]
pub struct Log {
    /// The policy's name (`idle`, `co-mpc1`, …).
    pub policy: String,
    /// Its control period (s).
    pub interval_s: f64,
    /// The vehicle's thruster power model (Eq. 34), for the commanded energy.
    pub power: PowerModel,
    /// The world the run happened in.
    pub scenario: Scenario,
    /// One row per control step.
    pub rows: Vec<LogRow>,
    /// The plant after the last step.
    pub end: EndState,
}

/// The plant after the last step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EndState {
    /// Simulated time (s): steps × the control period, the log's clock.
    pub t: f64,
    /// ζ.
    pub state: [f64; 12],
    /// World-frame velocity (m/s).
    pub velocity_world: [f64; 3],
    /// Energy drawn by the thrusters (Wh, from the actual thrust at the plant's step).
    pub energy_wh: f64,
}

/// One control step of a run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LogRow {
    /// Time (s).
    pub t: f64,
    /// Plant state ζ at t.
    pub state: [f64; 12],
    /// Reference ζ_d(t) (the scenario's, without the controller's lookahead).
    pub reference: [f64; 12],
    /// ‖e_η₁‖ (m).
    pub position_error_m: f64,
    /// ‖e_η₂‖ (degrees, angle differences wrapped to ±180°).
    pub orientation_error_deg: f64,
    /// ‖e_ν₁‖ (m/s).
    pub linear_velocity_error_mps: f64,
    /// ‖e_ν₂‖ (rad/s).
    pub angular_velocity_error_radps: f64,
    /// Commanded thrust from t on (N).
    pub command: [f64; 6],
    /// Actual thrust at t (N), after the rotor lag.
    pub thrust: [f64; 6],
    /// Electrical power of each thruster at t (W, Eq. 34 with the actual thrust).
    pub thruster_power_w: [f64; 6],
    /// Their sum (W).
    pub total_power_w: f64,
    /// p(f_T, ν) of the command at the measured twist (W, Eq. 20).
    pub system_power_w: f64,
    /// Largest |p| planned over the horizon (W; NaN without a solution).
    pub planned_power_max_w: f64,
    /// Whether the plan reached the study's power bound p_max (within 1 W).
    pub power_bound_reached: bool,
    /// Energy drawn so far (Wh, from the actual thrust).
    pub energy_wh: f64,
    /// How the step went (none for the idle policy).
    pub status: Option<StepStatus>,
    /// The solver's status name (`none` without a solver).
    pub solver_status: String,
    /// Iterations.
    pub iterations: usize,
    /// Solve time (µs).
    pub solve_time_us: f64,
    /// Predicted cost of the solution.
    pub predicted_cost: f64,
    /// Whether the problem's bounds were relaxed (Algorithm 5).
    pub bounds_relaxed: bool,
    /// Where the command came from (none for the idle policy).
    pub source: Option<CommandSource>,
    /// The iteration limit of the step's solve (0 without a solver).
    pub max_iter: usize,
    /// Whether the solve took at least its deadline.
    pub deadline_missed: bool,
    /// What Algorithm 5 did after a failed solve.
    pub failure_action: Option<FailureAction>,
    /// What the controller was given of the measurement.
    pub measurement: Measurement,
    /// The controller's estimate of the world-frame current (m/s; NaN without an estimator).
    pub current_estimate_mps: [f64; 3],
}

/// a − b wrapped to (−π, π].
pub fn angle_difference(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

fn norm3(v: &[f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// The four error norms of Eq. 36 at one instant: position (m), orientation (degrees),
/// linear (m/s) and angular velocity (rad/s).
pub fn error_norms(reference: &[f64; 12], state: &[f64; 12]) -> [f64; 4] {
    let d = |i: usize| reference[i] - state[i];
    [
        norm3(&[d(0), d(1), d(2)]),
        norm3(&[
            angle_difference(reference[3], state[3]),
            angle_difference(reference[4], state[4]),
            angle_difference(reference[5], state[5]),
        ])
        .to_degrees(),
        norm3(&[d(6), d(7), d(8)]),
        norm3(&[d(9), d(10), d(11)]),
    ]
}
