//! A closed-loop run's log as a ROS 2 bag.

use std::path::{Path, PathBuf};

use mpc::StepStatus;

use super::{CycleDiagnostics, McapRecorder, RecordError, RecorderOptions};
use crate::closed_loop::Log;

/// Write the log as a bag folder at `path`: first the reference path (`eompc/path`, one pose
/// per row); per control step the measured state (`pose_gt` and `/tf`), the reference
/// (`eompc/reference`), the command (`eompc/thrust` and the thruster inputs as rotor speeds),
/// the thrusters' power (`eompc/thruster_power`), the tracking errors
/// (`eompc/tracking_error`), and for a controller's steps the diagnostics
/// (`eompc/diagnostics`: status, iterations, solve time, p(f_T, ν), thruster power, energy;
/// their numbers on `eompc/cycle`); then the plant's state at the end (`pose_gt`, `/tf`).
/// The folder appears only when complete (written as `<path>.partial`, then renamed).
pub fn write_log(path: &Path, log: &Log, options: RecorderOptions) -> Result<PathBuf, RecordError> {
    let mut rec = McapRecorder::create_with(path, options)?;
    let path_poses: Vec<(f64, [f64; 12])> = log.rows.iter().map(|r| (r.t, r.reference)).collect();
    rec.record_path(log.rows.first().map_or(0.0, |r| r.t), &path_poses)?;
    for row in &log.rows {
        rec.record_odometry(row.t, &row.state)?;
        rec.record_transform(row.t, &row.state)?;
        rec.record_reference(row.t, &row.reference)?;
        rec.record_thrust(row.t, &row.command)?;
        rec.record_thruster_power(row.t, &row.thruster_power_w)?;
        rec.record_tracking_error(
            row.t,
            &[
                row.position_error_m,
                row.orientation_error_deg,
                row.linear_velocity_error_mps,
                row.angular_velocity_error_radps,
            ],
        )?;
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
    rec.record_odometry(log.end.t, &log.end.state)?;
    rec.record_transform(log.end.t, &log.end.state)?;
    rec.finish()
}
