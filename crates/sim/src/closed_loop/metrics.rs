//! The metrics of §7 as a function of a run's log: mean absolute errors (Eq. 36), thruster
//! energy (Eq. 35), peak power, power-bound activity, attitude, solve times and failures,
//! and the inspection's metrics along the path ([`PathMetrics`]).
//! The runner computes nothing else, so a saved log gives back exactly these numbers.

use mpc::StepStatus;
use serde::Serialize;
use uuv::power::{total_power, JOULES_PER_WH};

use super::log::Log;
use super::PathMetrics;

/// The metrics of one run (`metrics.json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Metrics {
    /// Controller name ("co-mpc1", …, "idle").
    pub controller: String,
    /// Current speed (m/s).
    pub current_mps: f64,
    /// Current direction (degrees from +x toward +y).
    pub current_direction_deg: f64,
    /// Simulated time (s): steps × the control period.
    pub duration_s: f64,
    /// Control steps.
    pub steps: usize,
    /// MAE of ‖e_η₁‖ (m).
    pub position_mae_m: f64,
    /// MAE of ‖e_η₂‖ (degrees).
    pub orientation_mae_deg: f64,
    /// MAE of ‖e_ν₁‖ (m/s).
    pub linear_velocity_mae_mps: f64,
    /// MAE of ‖e_ν₂‖ (rad/s).
    pub angular_velocity_mae_radps: f64,
    /// Thruster energy from the actual (lagged, saturated) thrust, integrated at the plant's
    /// step (Wh).
    pub energy_wh: f64,
    /// Eq. 35 with the commanded thrust held over each control period, as the paper (Wh).
    pub energy_command_wh: f64,
    /// Largest total thruster power at the control instants (W).
    pub peak_power_w: f64,
    /// Mean total thruster power (W).
    pub mean_power_w: f64,
    /// Fraction of solved steps whose plan reaches the study's power bound p_max (within
    /// 1 W) somewhere, whether or not the variant constrains p.
    pub power_constraint_active_fraction: f64,
    /// Largest |p(f_T, ν)| planned by any solved step (W).
    pub planned_power_max_w: f64,
    /// Median solve time (µs).
    pub solve_time_median_us: f64,
    /// 99th-percentile solve time (µs).
    pub solve_time_p99_us: f64,
    /// Longest solve (µs).
    pub solve_time_max_us: f64,
    /// Median iterations.
    pub iterations_median: f64,
    /// Steps whose solve failed (Algorithm 5 acted).
    pub failures: usize,
    /// Steps whose input was rejected.
    pub rejected_inputs: usize,
    /// Steps with relaxed bounds.
    pub relaxed_steps: usize,
    /// Largest |command| (N).
    pub max_abs_command_n: f64,
    /// Final state.
    pub final_state: [f64; 12],
    /// Final world-frame velocity (m/s).
    pub final_velocity_world: [f64; 3],
    /// Commands that were not finite (the plant treats them as zero).
    pub nonfinite_commands: usize,
    /// Largest |roll| over the control instants and the end (degrees).
    pub max_abs_roll_deg: f64,
    /// Largest |pitch| over the control instants and the end (degrees).
    pub max_abs_pitch_deg: f64,
    /// Highest z reached (m, z up: −1 is 1 m deep).
    pub highest_z_m: f64,
    /// The inspection's metrics along the scenario's path (none for a held pose).
    #[serde(flatten)]
    pub path: Option<PathMetrics>,
}

/// Mean absolute error (Eq. 36) of a series of error norms.
pub fn mean_absolute_error(errors: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = errors.fold((0.0, 0usize), |(s, n), e| (s + e.abs(), n + 1));
    if n == 0 {
        f64::NAN
    } else {
        s / n as f64
    }
}

/// The q-quantile of `v` (sorted in place), linearly interpolated; NaN if empty.
pub fn quantile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let pos = q * (v.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    v[lo] + (v[hi] - v[lo]) * (pos - lo as f64)
}

/// Σ P(command) over each control period, the previous command held through the delay
/// (Algorithm 7's energy integration, Eq. 35), in Wh.
fn command_energy_wh(log: &Log) -> f64 {
    let power = &log.power;
    let dt = log.interval_s;
    let mut applied = [0.0; 6];
    let mut joules = 0.0;
    for r in &log.rows {
        let solve = r.status.map(|_| r.solve_time_us);
        let delay = log.scenario.delay.at_step(dt, solve);
        if delay > 0.0 {
            joules += total_power(power, &applied) * delay;
        }
        if delay < dt {
            joules += total_power(power, &r.command) * (dt - delay);
        }
        applied = r.command;
    }
    joules / JOULES_PER_WH
}

impl Metrics {
    /// The metrics of a run from its log.
    pub fn of(log: &Log) -> Metrics {
        let rows = &log.rows;
        let solved: Vec<_> = rows
            .iter()
            .filter(|r| r.status == Some(StepStatus::Solved))
            .collect();
        let mut times: Vec<f64> = rows
            .iter()
            .filter(|r| r.status.is_some())
            .map(|r| r.solve_time_us)
            .collect();
        let mut iters: Vec<f64> = rows
            .iter()
            .filter(|r| r.status.is_some())
            .map(|r| r.iterations as f64)
            .collect();
        let active = solved.iter().filter(|r| r.power_bound_reached).count();
        let states = || rows.iter().map(|r| &r.state).chain([&log.end.state]);
        let count = |status| rows.iter().filter(|r| r.status == Some(status)).count();
        Metrics {
            controller: log.policy.clone(),
            current_mps: log.scenario.current.speed_mps,
            current_direction_deg: log.scenario.current.direction_deg,
            duration_s: rows.len() as f64 * log.interval_s,
            steps: rows.len(),
            position_mae_m: mean_absolute_error(rows.iter().map(|r| r.position_error_m)),
            orientation_mae_deg: mean_absolute_error(rows.iter().map(|r| r.orientation_error_deg)),
            linear_velocity_mae_mps: mean_absolute_error(
                rows.iter().map(|r| r.linear_velocity_error_mps),
            ),
            angular_velocity_mae_radps: mean_absolute_error(
                rows.iter().map(|r| r.angular_velocity_error_radps),
            ),
            energy_wh: log.end.energy_wh,
            energy_command_wh: command_energy_wh(log),
            peak_power_w: rows.iter().map(|r| r.total_power_w).fold(0.0, f64::max),
            mean_power_w: mean_absolute_error(rows.iter().map(|r| r.total_power_w)),
            power_constraint_active_fraction: if solved.is_empty() {
                0.0
            } else {
                active as f64 / solved.len() as f64
            },
            planned_power_max_w: solved
                .iter()
                .map(|r| r.planned_power_max_w)
                .fold(0.0, f64::max),
            solve_time_median_us: quantile(&mut times, 0.5),
            solve_time_p99_us: quantile(&mut times, 0.99),
            solve_time_max_us: times.iter().copied().fold(f64::NAN, f64::max),
            iterations_median: quantile(&mut iters, 0.5),
            failures: count(StepStatus::Failed),
            rejected_inputs: count(StepStatus::RejectedInput),
            relaxed_steps: rows.iter().filter(|r| r.bounds_relaxed).count(),
            max_abs_command_n: rows
                .iter()
                .flat_map(|r| r.command.iter())
                .fold(0.0, |m: f64, v| m.max(v.abs())),
            final_state: log.end.state,
            final_velocity_world: log.end.velocity_world,
            nonfinite_commands: rows
                .iter()
                .filter(|r| r.command.iter().any(|f| !f.is_finite()))
                .count(),
            max_abs_roll_deg: states()
                .map(|s| s[3].abs())
                .fold(0.0, f64::max)
                .to_degrees(),
            max_abs_pitch_deg: states()
                .map(|s| s[4].abs())
                .fold(0.0, f64::max)
                .to_degrees(),
            highest_z_m: states().map(|s| s[2]).fold(f64::NEG_INFINITY, f64::max),
            path: PathMetrics::of_scenario_path(log),
        }
    }
}
