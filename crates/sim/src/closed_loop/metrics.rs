//! The metrics of §7: mean absolute errors (Eq. 36), thruster energy (Eq. 35), peak power,
//! power-constraint activity, solve times and failures.

use mpc::StepStatus;
use serde::Serialize;

use super::log::LogRow;

/// The metrics of one run (`metrics.json`).
#[derive(Clone, Debug, Serialize)]
pub struct Metrics {
    /// Controller name ("co-mpc1", …, "idle").
    pub controller: String,
    /// Current speed (m/s).
    pub current_mps: f64,
    /// Current direction (degrees from +x toward +y).
    pub current_direction_deg: f64,
    /// Simulated time (s).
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
    /// Fraction of solved steps whose plan reaches the power bound somewhere (within 1 W).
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

/// a − b wrapped to (−π, π].
pub fn angle_difference(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let pos = q * (v.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    v[lo] + (v[hi] - v[lo]) * (pos - lo as f64)
}

/// Metrics of a run from its log; `energy_command_j` is Σ P(command) Δt of the run and
/// `power_max` the upper power bound of the controller (for the activity fraction).
#[allow(clippy::too_many_arguments)]
pub fn compute_metrics(
    controller: &str,
    current_mps: f64,
    current_direction_deg: f64,
    rows: &[LogRow],
    energy_wh: f64,
    energy_command_wh: f64,
    power_max: f64,
    final_state: [f64; 12],
    final_velocity_world: [f64; 3],
) -> Metrics {
    let solved: Vec<&LogRow> = rows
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
    let active = solved
        .iter()
        .filter(|r| r.planned_power_max_w >= power_max - 1.0)
        .count();
    let duration = match (rows.first(), rows.last()) {
        (Some(a), Some(b)) if rows.len() > 1 => b.t - a.t + (b.t - a.t) / (rows.len() - 1) as f64,
        _ => 0.0,
    };
    Metrics {
        controller: controller.to_string(),
        current_mps,
        current_direction_deg,
        duration_s: duration,
        steps: rows.len(),
        position_mae_m: mean_absolute_error(rows.iter().map(|r| r.position_error_m)),
        orientation_mae_deg: mean_absolute_error(rows.iter().map(|r| r.orientation_error_deg)),
        linear_velocity_mae_mps: mean_absolute_error(
            rows.iter().map(|r| r.linear_velocity_error_mps),
        ),
        angular_velocity_mae_radps: mean_absolute_error(
            rows.iter().map(|r| r.angular_velocity_error_radps),
        ),
        energy_wh,
        energy_command_wh,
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
        failures: rows
            .iter()
            .filter(|r| r.status == Some(StepStatus::Failed))
            .count(),
        rejected_inputs: rows
            .iter()
            .filter(|r| r.status == Some(StepStatus::RejectedInput))
            .count(),
        relaxed_steps: rows.iter().filter(|r| r.bounds_relaxed).count(),
        max_abs_command_n: rows
            .iter()
            .flat_map(|r| r.command.iter())
            .fold(0.0, |m: f64, v| m.max(v.abs())),
        final_state,
        final_velocity_world,
    }
}
