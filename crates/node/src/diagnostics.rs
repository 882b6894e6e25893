//! The per-cycle `diagnostic_msgs/DiagnosticArray`: what was commanded and why, the solver's
//! report, power and energy, timing, and the counts of refused inputs.

use crate::cycle::{Condition, CycleResult};
use crate::inbox::Snapshot;
use crate::reference::TargetKind;
use rosmsg::{DiagnosticArray, DiagnosticStatus, Header, Level, Time};

/// Timing of one cycle [µs].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CycleTiming {
    /// Woke − deadline.
    pub jitter_us: f64,
    /// Command published − state received (NaN without a fresh state).
    pub latency_us: f64,
    /// Deadlines skipped so far.
    pub missed_deadlines: u64,
}

/// Everything a status reports.
pub struct CycleReport<'a> {
    /// Which component (`rexrov2/eompc: controller`).
    pub name: &'a str,
    /// The namespace, as hardware id.
    pub hardware_id: &'a str,
    /// Cycle number from 0.
    pub cycle: u64,
    /// Stamp of this cycle's messages.
    pub stamp: Time,
    /// The cycle's result.
    pub result: &'a CycleResult,
    /// Where the target came from.
    pub target_kind: TargetKind,
    /// What the inbox held.
    pub inputs: &'a Snapshot,
    /// Timing.
    pub timing: CycleTiming,
    /// The state timeout [s].
    pub timeout_s: f64,
}

fn level_and_message(report: &CycleReport<'_>) -> (Level, String) {
    let r = report.result;
    match &r.condition {
        Condition::Tracking => {
            let status = r.command.as_ref().map_or("", |c| c.status.as_str());
            if r.clipped || r.command.as_ref().is_some_and(|c| !c.finite_and_bounded) {
                (
                    Level::Warn,
                    format!("{status}: command clipped to the thruster limit"),
                )
            } else {
                (
                    Level::Ok,
                    format!("{status}: tracking ({})", report.target_kind.name()),
                )
            }
        }
        Condition::NoState => (Level::Stale, "no state received yet: zero thrust".into()),
        Condition::Stale { age_s } => (
            Level::Stale,
            format!(
                "no fresh state for {age_s:.3} s (timeout {} s): zero thrust",
                report.timeout_s
            ),
        ),
        Condition::NonFiniteCommand => (
            Level::Error,
            "the controller returned a non-finite command: zero thrust".into(),
        ),
        Condition::ShutDown => (Level::Ok, "shut down: zero thrust".into()),
    }
}

/// The status of one cycle.
pub fn cycle_status(report: &CycleReport<'_>) -> DiagnosticStatus {
    let (level, message) = level_and_message(report);
    let r = report.result;
    let mut s = DiagnosticStatus::new(level, report.name, message, report.hardware_id);
    let stamp = |t: Time| format!("{}.{:09}", t.sec, t.nanosec);
    s.push("cycle", report.cycle);
    s.push("stamp", stamp(report.stamp));
    s.push(
        "state_stamp",
        r.state.map_or_else(|| "none".into(), |st| stamp(st.stamp)),
    );
    s.push("state_is_new", report.inputs.state_is_new);
    s.push("target_source", report.target_kind.name());
    if let TargetKind::Trajectory { t } = report.target_kind {
        s.push("trajectory_time_s", t);
    }
    let (status, iterations, solve_time_us) = r.command.as_ref().map_or(("none", 0, 0.0), |c| {
        (c.status.as_str(), c.iterations, c.solve_time_us)
    });
    s.push("status", status);
    s.push("iterations", iterations);
    s.push("solve_time_us", solve_time_us);
    s.push(
        "predicted_system_power_w",
        r.command.as_ref().map_or(0.0, |c| c.system_power_w),
    );
    s.push("system_power_w", r.system_power_w);
    s.push("thruster_power_w", r.thruster_power_w);
    s.push("energy_wh", r.energy_wh);
    s.push("zero_thrust", r.condition.is_zero_thrust());
    s.push("clipped", r.clipped);
    s.push("jitter_us", report.timing.jitter_us);
    s.push("latency_us", report.timing.latency_us);
    s.push("missed_deadlines", report.timing.missed_deadlines);
    s.push(
        "solver_deadlines_missed",
        r.command.as_ref().map_or(0, |c| c.solver_deadlines_missed),
    );
    if let Some((v, sd)) = r.command.as_ref().and_then(|c| c.current_estimate) {
        const KEYS: [(&str, &str); 3] = [
            ("current_estimate_x_mps", "current_estimate_x_std_mps"),
            ("current_estimate_y_mps", "current_estimate_y_std_mps"),
            ("current_estimate_z_mps", "current_estimate_z_std_mps"),
        ];
        for (i, (value, std)) in KEYS.iter().enumerate() {
            s.push(value, v[i]);
            s.push(std, sd[i]);
        }
    }
    let c = &report.inputs.counts;
    s.push("states_accepted", c.accepted);
    s.push("states_superseded", c.superseded);
    s.push("rejected_non_finite", c.non_finite);
    s.push("rejected_quaternion", c.quaternion);
    s.push("rejected_ned_frame", c.ned_frame);
    s.push("rejected_stale", c.stale);
    s.push("rejected_future", c.future);
    s.push("rejected_out_of_order", c.out_of_order);
    s.push("rejected_malformed", c.malformed);
    s.push("targets_rejected", report.inputs.targets_rejected);
    s.push("currents_rejected", report.inputs.currents_rejected);
    s
}

/// The array published on `eompc/diagnostics`.
pub fn cycle_diagnostics(report: &CycleReport<'_>) -> DiagnosticArray {
    DiagnosticArray {
        header: Header::new(report.stamp, ""),
        status: vec![cycle_status(report)],
    }
}
