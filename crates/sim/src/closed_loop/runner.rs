//! The one closed-loop runner (Algorithm 7 against the plant instead of Gazebo): every policy,
//! idle or MPC, goes through it; the scenario's faults act in it (the plant's vehicle and
//! thrusters, the sensor between plant and controller); it writes the log and nothing else.

use std::fmt;

use uuv::power::{thruster_power, PowerModel};
use uuv::VehicleParams;

use super::log::{error_norms, EndState, Log, LogRow};
use super::policy::{Delay, Policy};
use crate::faults::Sensor;
use crate::plant::{Plant, PlantError};
use crate::scenario::{Reference, Scenario, ScenarioError, HOLD_DURATION_S, MAX_DURATION_S};

/// Why a run stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum RunError {
    /// The plant could not be built or its state became non-finite.
    Plant(PlantError),
    /// A scenario value makes no sense, or its reference cannot be loaded.
    Scenario(ScenarioError),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Plant(e) => write!(f, "plant: {e}"),
            RunError::Scenario(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for RunError {}

/// The most control steps (log rows) of one run: 10⁷, 23 days at 5 Hz, some 5 GB of log.
pub const MAX_STEPS: usize = 10_000_000;

fn scenario_error(field: &str, message: String) -> RunError {
    RunError::Scenario(ScenarioError {
        field: field.into(),
        message,
    })
}

/// A scenario made ready to run: validated, its reference loaded, its start state known.
#[derive(Clone, Debug)]
pub struct World {
    /// The scenario.
    pub scenario: Scenario,
    /// Its reference.
    pub reference: Reference,
    /// ζ(0): the start position (or the reference's), at rest, the reference's attitude there.
    pub start: [f64; 12],
}

impl World {
    /// Validate `scenario` and load its reference.
    pub fn new(scenario: &Scenario) -> Result<World, RunError> {
        scenario.validate().map_err(RunError::Scenario)?;
        let reference = scenario.reference.load().map_err(RunError::Scenario)?;
        Ok(World::with_reference(scenario, reference))
    }

    /// `scenario` with a reference already loaded from it (to share one trajectory).
    pub fn with_reference(scenario: &Scenario, reference: Reference) -> World {
        use mpc::ReferenceSource;
        let mut start = reference.reference(0.0);
        if let Some(p) = scenario.start {
            start[..3].copy_from_slice(&p);
        }
        start[6..].iter_mut().for_each(|v| *v = 0.0);
        World {
            scenario: scenario.clone(),
            reference,
            start,
        }
    }

    /// The simulated time: the scenario's, else the reference's, else a held pose's 60 s.
    pub fn duration(&self) -> f64 {
        self.scenario
            .duration_s
            .or(self.reference.duration())
            .unwrap_or(HOLD_DURATION_S)
    }
}

/// Run `policy` in `world`; `progress(step, steps)` is called after each step.
pub fn run(
    policy: &mut Policy,
    world: &World,
    params: &VehicleParams,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Log, RunError> {
    let scenario = &world.scenario;
    let dt = policy.interval(scenario.idle_rate_hz);
    if !(dt.is_finite() && dt > 0.0) {
        return Err(scenario_error(
            "idle_rate_hz",
            format!("the control interval must be positive, got {dt} s"),
        ));
    }
    let duration = world.duration();
    if !(duration.is_finite() && duration > 0.0 && duration <= MAX_DURATION_S) {
        return Err(scenario_error(
            "duration_s",
            format!("must be positive and at most {MAX_DURATION_S:e} s, got {duration}"),
        ));
    }
    if let Delay::Fixed(d) = scenario.delay {
        if !(d.is_finite() && (0.0..dt).contains(&d)) {
            return Err(scenario_error(
                "delay",
                format!("a fixed delay must be in [0, {dt}) s, got {d}"),
            ));
        }
    }
    let steps = (duration / dt).round().max(1.0);
    if steps > MAX_STEPS as f64 {
        return Err(scenario_error(
            "duration_s",
            format!(
                "{duration} s at {} Hz is {steps:e} control steps, more than a run keeps \
                 ({MAX_STEPS:e}); shorten the run or lower the rate",
                1.0 / dt
            ),
        ));
    }
    let steps = steps as usize;
    let mut plant = Plant::new(
        &scenario.plant_params(params),
        scenario.plant_config(),
        world.start,
    )
    .map_err(RunError::Plant)?;
    let mut sensor = Sensor::new(scenario.faults.sensor.as_ref());
    let power = PowerModel::from_params(params);
    // Reserved up to a day at 5 Hz; a longer log grows as it goes.
    let mut rows = Vec::with_capacity(steps.min(1 << 19));
    let mut applied = [0.0; 6];
    for k in 0..steps {
        let t = k as f64 * dt;
        let (measured, measurement) = sensor.measure(plant.measured_state(), t);
        let decision = policy.decide(&measured, t, &world.reference);
        let (command, diag) = (decision.command, decision.diagnostics);
        let state = plant.state();
        let reference = mpc::ReferenceSource::reference(&world.reference, t);
        let thrust = plant.thrust();
        let thruster_power_w: [f64; 6] =
            core::array::from_fn(|j| thruster_power(&power, thrust[j]));
        let [position_error_m, orientation_error_deg, linear_velocity_error_mps, angular_velocity_error_radps] =
            error_norms(&reference, &state);
        rows.push(LogRow {
            t,
            state,
            reference,
            position_error_m,
            orientation_error_deg,
            linear_velocity_error_mps,
            angular_velocity_error_radps,
            command,
            thrust,
            thruster_power_w,
            total_power_w: thruster_power_w.iter().sum(),
            system_power_w: diag.map_or(f64::NAN, |d| d.system_power_w),
            planned_power_max_w: diag.map_or(f64::NAN, |d| d.planned_power_max_w),
            power_bound_reached: diag.is_some_and(|d| d.power_bound_reached),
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
            max_iter: diag.map_or(0, |d| d.max_iter),
            deadline_missed: diag.is_some_and(|d| d.deadline_missed),
            failure_action: diag.and_then(|d| d.failure_action),
            measurement,
            current_estimate_mps: diag.map_or([f64::NAN; 3], |d| d.current_estimate_mps),
        });
        // Zero-order hold, after the computation delay.
        let delay = scenario.delay.at_step(dt, diag.map(|d| d.solve_time_us));
        if delay > 0.0 {
            plant.advance(&applied, delay).map_err(RunError::Plant)?;
        }
        if delay < dt {
            plant
                .advance(&command, dt - delay)
                .map_err(RunError::Plant)?;
        }
        applied = command;
        progress(k + 1, steps);
    }
    Ok(Log {
        policy: policy.name(),
        interval_s: dt,
        power,
        scenario: scenario.clone(),
        rows,
        end: EndState {
            t: steps as f64 * dt,
            state: plant.state(),
            velocity_world: plant.velocity_world(),
            energy_wh: plant.energy_wh(),
        },
    })
}
