//! Hand-made runs with known numbers, for tests and for trying figures without simulating.

use crate::reproduction::RunData;
use mpc::{CommandSource, StepStatus, Variant};
use sim::closed_loop::{compute_metrics, LogRow};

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
        energy_wh: 0.0,
        status: Some(StepStatus::Solved),
        solver_status: "solved".into(),
        iterations: 3,
        solve_time_us: 1000.0,
        predicted_cost: 0.0,
        bounds_relaxed: false,
        source: Some(CommandSource::Solution),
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

/// A run of `variant` at `current_mps` from `rows`, its metrics computed from them; the
/// command energy (Table 7's Eq. 35) is given, the plant's energy is the last row's.
pub fn run(
    variant: Variant,
    current_mps: f64,
    rows: Vec<LogRow>,
    energy_command_wh: f64,
) -> RunData {
    let last = rows.last().map_or([0.0; 12], |r| r.state);
    let energy_wh = rows.last().map_or(0.0, |r| r.energy_wh);
    let metrics = compute_metrics(
        variant.slug(),
        current_mps,
        90.0,
        &rows,
        energy_wh,
        energy_command_wh,
        500.0,
        last,
        [last[6], last[7], last[8]],
    );
    RunData {
        variant,
        current_mps,
        rows,
        metrics,
    }
}
