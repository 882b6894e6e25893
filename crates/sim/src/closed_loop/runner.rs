//! The closed-loop runner (Algorithm 7 against the plant instead of Gazebo).

use std::fmt;

use mpc::{Controller, Target};
use trajectory::Trajectory;
use uuv::power::{thruster_power, total_power, PowerModel, JOULES_PER_WH};
use uuv::VehicleParams;

use super::log::LogRow;
use super::metrics::{angle_difference, compute_metrics, Metrics};
use crate::current::OceanCurrent;
use crate::plant::{Plant, PlantConfig, PlantError};

/// When a command takes effect after its control instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Delay {
    /// At once (the default).
    None,
    /// After a fixed time (s); the previous command holds until then.
    Fixed(f64),
    /// After the measured solve time.
    Measured,
}

/// Who computes the thrust.
pub enum Policy {
    /// All thrusters off.
    Idle,
    /// An MPC controller.
    Mpc(Box<Controller>),
}

impl Policy {
    fn name(&self) -> String {
        match self {
            Policy::Idle => "idle".into(),
            Policy::Mpc(c) => c.config().variant.slug().into(),
        }
    }
}

/// What is simulated besides the controller and the trajectory.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The plant's settings (current, step, lag, noise …).
    pub plant: PlantConfig,
    /// Control rate for the idle policy (the MPC brings its own).
    pub idle_rate_hz: f64,
    /// Simulated time (s); `None` = until the trajectory ends.
    pub duration: Option<f64>,
    /// Start state; `None` = the reference at t = 0, at rest.
    pub start: Option<[f64; 12]>,
    /// Computation delay.
    pub delay: Delay,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            plant: PlantConfig::default(),
            idle_rate_hz: 5.0,
            duration: None,
            start: None,
            delay: Delay::None,
        }
    }
}

/// Why a run stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum RunError {
    /// The plant could not be built or its state became non-finite.
    Plant(PlantError),
    /// A setting makes no sense.
    Config(String),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Plant(e) => write!(f, "plant: {e}"),
            RunError::Config(m) => write!(f, "scenario: {m}"),
        }
    }
}

impl std::error::Error for RunError {}

/// A finished run: the log, its metrics and the plant's final state.
#[derive(Clone, Debug)]
pub struct RunOutput {
    /// One row per control step.
    pub rows: Vec<LogRow>,
    /// The metrics of §7.
    pub metrics: Metrics,
}

/// Run `policy` along `trajectory` in `scenario`; `progress(step, steps)` is called each step.
pub fn run(
    policy: &mut Policy,
    trajectory: &Trajectory,
    scenario: &Scenario,
    params: &VehicleParams,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RunOutput, RunError> {
    let dt = match policy {
        Policy::Idle => 1.0 / scenario.idle_rate_hz,
        Policy::Mpc(c) => c.interval(),
    };
    if !(dt.is_finite() && dt > 0.0) {
        return Err(RunError::Config(format!(
            "control interval must be positive, got {dt}"
        )));
    }
    let t0 = trajectory.start_time();
    let duration = scenario.duration.unwrap_or(trajectory.end_time() - t0);
    if !(duration.is_finite() && duration > 0.0) {
        return Err(RunError::Config(format!(
            "duration must be positive, got {duration}"
        )));
    }
    if let Delay::Fixed(d) = scenario.delay {
        if !(d.is_finite() && (0.0..dt).contains(&d)) {
            return Err(RunError::Config(format!(
                "a fixed delay must be in [0, {dt}) s, got {d}"
            )));
        }
    }
    let steps = (duration / dt).round().max(1.0) as usize;
    let start = scenario.start.unwrap_or_else(|| {
        let mut s = trajectory.reference(t0).state;
        s[6..].iter_mut().for_each(|v| *v = 0.0);
        s
    });
    let mut plant = Plant::new(params, scenario.plant, start).map_err(RunError::Plant)?;
    let power = PowerModel::from_params(params);
    let (lookahead, preview, power_max) = match policy {
        Policy::Idle => (0.0, false, f64::INFINITY),
        Policy::Mpc(c) => (
            c.config().reference.lookahead_s,
            c.uses_preview(),
            c.config().constraints.power_max,
        ),
    };
    let preview_len = match policy {
        Policy::Mpc(c) => c.preview_len(),
        Policy::Idle => 0,
    };
    let mut targets = vec![[0.0; 12]; preview_len];
    let mut rows = Vec::with_capacity(steps);
    let mut applied = [0.0; 6];
    let mut energy_command_j = 0.0;
    for k in 0..steps {
        let t = k as f64 * dt;
        let measured = plant.measured_state();
        let reference = trajectory.reference(t0 + t).state;
        let (command, diag) = match policy {
            Policy::Idle => ([0.0; 6], None),
            Policy::Mpc(c) => {
                let cmd = if preview {
                    for (j, tg) in targets.iter_mut().enumerate() {
                        *tg = trajectory
                            .reference(t0 + t + lookahead + j as f64 * dt)
                            .state;
                    }
                    c.step_with(&measured, Target::Preview(&targets))
                } else {
                    let target = trajectory.reference(t0 + t + lookahead).state;
                    c.step(&measured, &target)
                };
                (cmd.thrust, Some(cmd.diagnostics))
            }
        };
        let state = plant.state();
        let thrust = plant.thrust();
        let thruster_power_w: [f64; 6] =
            core::array::from_fn(|j| thruster_power(&power, thrust[j]));
        rows.push(LogRow {
            t,
            state,
            reference,
            position_error_m: norm3(&[
                reference[0] - state[0],
                reference[1] - state[1],
                reference[2] - state[2],
            ]),
            orientation_error_deg: norm3(&[
                angle_difference(reference[3], state[3]),
                angle_difference(reference[4], state[4]),
                angle_difference(reference[5], state[5]),
            ])
            .to_degrees(),
            linear_velocity_error_mps: norm3(&[
                reference[6] - state[6],
                reference[7] - state[7],
                reference[8] - state[8],
            ]),
            angular_velocity_error_radps: norm3(&[
                reference[9] - state[9],
                reference[10] - state[10],
                reference[11] - state[11],
            ]),
            command,
            thrust,
            thruster_power_w,
            total_power_w: thruster_power_w.iter().sum(),
            system_power_w: diag.map_or(f64::NAN, |d| d.system_power_w),
            planned_power_max_w: diag.map_or(f64::NAN, |d| d.planned_power_max_w),
            energy_wh: plant.energy_wh(),
            status: diag.map(|d| d.status),
            solver_status: diag
                .and_then(|d| d.solver_status)
                .map_or_else(|| "none".into(), |s| s.to_string()),
            iterations: diag.map_or(0, |d| d.iterations),
            solve_time_us: diag.map_or(0.0, |d| d.solve_time_us),
            predicted_cost: diag.map_or(f64::NAN, |d| d.predicted_cost),
            bounds_relaxed: diag.is_some_and(|d| d.bounds_relaxed),
            source: diag.map(|d| d.source),
        });
        // Zero-order hold, after the computation delay.
        let delay = match scenario.delay {
            Delay::None => 0.0,
            Delay::Fixed(d) => d,
            Delay::Measured => diag.map_or(0.0, |d| (d.solve_time_us * 1e-6).min(dt)),
        };
        if delay > 0.0 {
            plant.advance(&applied, delay).map_err(RunError::Plant)?;
            energy_command_j += total_power(&power, &applied) * delay;
        }
        if delay < dt {
            plant
                .advance(&command, dt - delay)
                .map_err(RunError::Plant)?;
            energy_command_j += total_power(&power, &command) * (dt - delay);
        }
        applied = command;
        progress(k + 1, steps);
    }
    let current: &OceanCurrent = &scenario.plant.current;
    let metrics = compute_metrics(
        &policy.name(),
        current.speed,
        current.horizontal_angle.to_degrees(),
        &rows,
        plant.energy_wh(),
        energy_command_j / JOULES_PER_WH,
        power_max,
        plant.state(),
        plant.velocity_world(),
    );
    Ok(RunOutput { rows, metrics })
}

fn norm3(v: &[f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}
