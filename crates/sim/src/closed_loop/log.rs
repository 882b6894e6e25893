//! The per-control-step log and its CSV form.

use std::io::Write;
use std::path::Path;

use mpc::{CommandSource, StepStatus};
use serde::Serialize;

/// One control step of a run.
#[derive(Clone, Debug, Serialize)]
pub struct LogRow {
    /// Time (s).
    pub t: f64,
    /// Plant state ζ at t.
    pub state: [f64; 12],
    /// Reference ζ_d(t).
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
    /// Energy drawn so far (Wh, from the actual thrust).
    pub energy_wh: f64,
    /// How the step went.
    pub status: Option<StepStatus>,
    /// The solver's status name.
    pub solver_status: String,
    /// Iterations.
    pub iterations: usize,
    /// Solve time (µs).
    pub solve_time_us: f64,
    /// Predicted cost of the solution.
    pub predicted_cost: f64,
    /// Whether the problem's bounds were relaxed (Algorithm 5).
    pub bounds_relaxed: bool,
    /// Where the command came from.
    pub source: Option<CommandSource>,
}

const STATE_NAMES: [&str; 12] = [
    "x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r",
];

/// Write the log as CSV (a header row, then one row per step) to `path`, via a temporary file
/// renamed into place so that an error never leaves a half-written log.
pub fn write_csv(path: &Path, rows: &[LogRow]) -> std::io::Result<()> {
    let tmp = path.with_extension("csv.tmp");
    {
        let file = std::fs::File::create(&tmp)?;
        let mut w = std::io::BufWriter::new(file);
        let mut header: Vec<String> = vec!["t".into()];
        header.extend(STATE_NAMES.iter().map(|s| s.to_string()));
        header.extend(STATE_NAMES.iter().map(|s| format!("ref_{s}")));
        header.extend(
            [
                "position_error_m",
                "orientation_error_deg",
                "linear_velocity_error_mps",
                "angular_velocity_error_radps",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        header.extend((1..=6).map(|j| format!("command_{j}_n")));
        header.extend((1..=6).map(|j| format!("thrust_{j}_n")));
        header.extend((1..=6).map(|j| format!("power_{j}_w")));
        header.extend(
            [
                "total_power_w",
                "system_power_w",
                "planned_power_max_w",
                "energy_wh",
                "status",
                "solver_status",
                "iterations",
                "solve_time_us",
                "predicted_cost",
                "bounds_relaxed",
                "source",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        writeln!(w, "{}", header.join(","))?;
        for r in rows {
            let mut f: Vec<String> = vec![num(r.t)];
            f.extend(r.state.iter().map(|v| num(*v)));
            f.extend(r.reference.iter().map(|v| num(*v)));
            f.extend(
                [
                    r.position_error_m,
                    r.orientation_error_deg,
                    r.linear_velocity_error_mps,
                    r.angular_velocity_error_radps,
                ]
                .map(num),
            );
            f.extend(r.command.iter().map(|v| num(*v)));
            f.extend(r.thrust.iter().map(|v| num(*v)));
            f.extend(r.thruster_power_w.iter().map(|v| num(*v)));
            f.extend(
                [
                    r.total_power_w,
                    r.system_power_w,
                    r.planned_power_max_w,
                    r.energy_wh,
                ]
                .map(num),
            );
            f.push(
                r.status
                    .map(|s| format!("{s:?}").to_lowercase())
                    .unwrap_or_else(|| "idle".into()),
            );
            f.push(r.solver_status.clone());
            f.push(r.iterations.to_string());
            f.push(num(r.solve_time_us));
            f.push(num(r.predicted_cost));
            f.push(r.bounds_relaxed.to_string());
            f.push(match r.source {
                None => "none".into(),
                Some(CommandSource::Solution) => "solution".into(),
                Some(CommandSource::PreviousPlan(k)) => format!("previous_plan_{k}"),
                Some(CommandSource::Zero) => "zero".into(),
            });
            writeln!(w, "{}", f.join(","))?;
        }
        w.flush()?;
    }
    std::fs::rename(&tmp, path)
}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

/// Write the log as MCAP in the ROS 2 profile ([`crate::record`]): per row the measured state
/// (`pose_gt`), the reference (`eompc/reference`) and the command (`eompc/thrust` and the
/// thruster inputs as rotor speeds); per control step the diagnostics (`eompc/diagnostics`:
/// status, iterations, solve time, p(f_T, ν), thruster power, energy). The file appears
/// only when complete (written as `<path>.partial`, then renamed).
pub fn write_mcap(
    path: &Path,
    rows: &[LogRow],
    options: crate::record::RecorderOptions,
) -> Result<std::path::PathBuf, crate::record::RecordError> {
    use crate::record::{CycleDiagnostics, McapRecorder};
    let mut rec = McapRecorder::create_with(path, options)?;
    for row in rows {
        rec.record_odometry(row.t, &row.state)?;
        rec.record_reference(row.t, &row.reference)?;
        rec.record_thrust(row.t, &row.command)?;
        if let Some(status) = row.status {
            rec.record_diagnostics(
                row.t,
                &CycleDiagnostics {
                    status: row.solver_status.clone(),
                    iterations: row.iterations,
                    solve_time_us: row.solve_time_us,
                    system_power_w: row.system_power_w,
                    thruster_power_w: row.total_power_w,
                    energy_wh: row.energy_wh,
                    ok: status == StepStatus::Solved,
                },
            )?;
        }
    }
    rec.finish()
}
