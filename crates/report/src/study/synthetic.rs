//! Hand-made runs with known numbers, for tests and for trying figures without simulating.

use mpc::{CommandSource, ControllerConfig, StepStatus, Variant};
use sim::closed_loop::{EndState, Log, LogRow, Metrics};
use sim::experiment::{ControllerSpec, RunResult, RunSpec};
use sim::scenario::{ReferenceSpec, Scenario};

/// Control period of the synthetic rows, s (R_c = 5 Hz).
pub const STEP_S: f64 = 0.2;

/// A solved control step at time `t`: the reference runs along +x at 0.2 m/s at 2 m depth,
/// the vehicle sits on it (all errors 0), no thrust, no energy. Change fields as needed.
pub fn row(t: f64) -> LogRow {
    let mut reference = [0.0; 12];
    reference[0] = 0.2 * t;
    reference[2] = -2.0;
    reference[6] = 0.2;
    LogRow {
        t,
        state: reference,
        reference,
        position_error_m: 0.0,
        orientation_error_deg: 0.0,
        linear_velocity_error_mps: 0.0,
        angular_velocity_error_radps: 0.0,
        command: [0.0; 6],
        thrust: [0.0; 6],
        thruster_power_w: [0.0; 6],
        total_power_w: 0.0,
        system_power_w: 0.0,
        planned_power_max_w: 0.0,
        power_bound_reached: false,
        energy_wh: 0.0,
        status: Some(StepStatus::Solved),
        solver_status: "solved".into(),
        iterations: 3,
        solve_time_us: 1000.0,
        predicted_cost: 0.0,
        bounds_relaxed: false,
        source: Some(CommandSource::Solution),
        max_iter: 100,
        deadline_missed: false,
        failure_action: None,
        measurement: Default::default(),
        current_estimate_mps: [f64::NAN; 3],
    }
}

/// `steps` rows from [`row`], each passed through `shape(step, &mut row)`.
pub fn rows(steps: usize, mut shape: impl FnMut(usize, &mut LogRow)) -> Vec<LogRow> {
    (0..steps)
        .map(|k| {
            let mut r = row(k as f64 * STEP_S);
            shape(k, &mut r);
            r
        })
        .collect()
}

/// A run of `variant` (its paper configuration) at `current_mps` from `rows`, its metrics
/// computed from them, then the command energy (Table 7's Eq. 35) set to the one given; the
/// plant's energy is the last row's.
pub fn run(
    variant: Variant,
    current_mps: f64,
    rows: Vec<LogRow>,
    energy_command_wh: f64,
) -> RunResult {
    let last = rows.last().map_or([0.0; 12], |r| r.state);
    let mut scenario = Scenario::new(ReferenceSpec::Preset("blue-endeavour".into()));
    scenario.current.speed_mps = current_mps;
    let params = uuv::VehicleParams::rexrov2().expect("the embedded RexROV 2 is valid");
    let power = uuv::power::PowerModel::from_params(&params);
    let log = Log {
        policy: variant.slug().into(),
        interval_s: STEP_S,
        power,
        scenario: scenario.clone(),
        end: EndState {
            t: rows.last().map_or(0.0, |r| r.t + STEP_S),
            state: last,
            velocity_world: [last[6], last[7], last[8]],
            energy_wh: rows.last().map_or(0.0, |r| r.energy_wh),
        },
        rows,
    };
    let mut metrics = Metrics::of(&log);
    metrics.energy_command_wh = energy_command_wh;
    RunResult {
        spec: RunSpec {
            name: format!("{}-current-{current_mps:.1}", variant.slug()),
            controller: ControllerSpec::Mpc(Box::new(ControllerConfig::paper(variant))),
            scenario,
        },
        log,
        metrics,
        wall_s: 0.0,
    }
}
