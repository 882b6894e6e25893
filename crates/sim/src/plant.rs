//! The plant: the high-fidelity vehicle simulator the controllers are tested in (SPEC §3).
//!
//! Full 6×6 added mass, current through the velocity relative to the water, saturated and
//! lagged thrusters, Gazebo's partial-submersion buoyancy, fixed-step RK4 over the 12 vehicle
//! states, the 6 rotor speeds and the energy drawn (from the actual thrust).

pub mod buoyancy;
pub mod noise;
pub mod thrusters;

use crate::current::{CurrentTurn, OceanCurrent};
use crate::faults::{CurrentProcess, CurrentVariation, StuckThruster};
use core::fmt;
use noise::{NoiseSource, SensorNoise};
use thrusters::{sanitize, CommandFlags};
use uuv::power::{total_power, PowerModel, JOULES_PER_WH};
use uuv::thruster::{rotor_speed_command, rotor_thrust};
use uuv::{Model, ParamsError, VehicleParams};

/// Integrated state: 12 vehicle states, 6 rotor speeds, energy [J].
const N: usize = 19;

/// How the plant is simulated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantConfig {
    /// Fixed RK4 step [s] (Gazebo's physics runs at 2 ms).
    pub step: f64,
    /// The ocean current.
    pub current: OceanCurrent,
    /// First-order lag on rotor speed (τ from the vehicle); off = thrust follows the command.
    pub thruster_lag: bool,
    /// Gazebo's buoyancy that falls off near the surface; off = always fully submerged.
    pub partial_submersion: bool,
    /// Noise on [`Plant::measured_state`]; `None` = exact.
    pub noise: Option<SensorNoise>,
    /// The current varies about `current`; `None` = steady.
    pub current_variation: Option<CurrentVariation>,
    /// The current's direction turns during the run; `None` = steady.
    pub current_turn: Option<CurrentTurn>,
    /// A thruster stuck from some time on; `None` = all work.
    pub stuck_thruster: Option<StuckThruster>,
}

impl Default for PlantConfig {
    /// 2 ms steps, no current, thruster lag and partial submersion on, no noise, no fault.
    fn default() -> Self {
        PlantConfig {
            step: 0.002,
            current: OceanCurrent::NONE,
            thruster_lag: true,
            partial_submersion: true,
            noise: None,
            current_variation: None,
            current_turn: None,
            stuck_thruster: None,
        }
    }
}

/// Why the plant could not be built or stepped.
#[derive(Debug, Clone, PartialEq)]
pub enum PlantError {
    /// The vehicle parameters are not valid.
    Params(ParamsError),
    /// A configuration value makes no sense.
    Config {
        /// The setting, e.g. `step`.
        field: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// The initial state has a NaN or infinite entry.
    NonFiniteInitialState {
        /// Index of the first bad entry.
        index: usize,
    },
    /// Integration produced a NaN or infinite state; the plant keeps its last finite state.
    NonFiniteState {
        /// Simulated time of the last finite state [s].
        time: f64,
    },
}

impl fmt::Display for PlantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlantError::Params(e) => write!(f, "{e}"),
            PlantError::Config { field, reason } => write!(f, "plant setting `{field}`: {reason}"),
            PlantError::NonFiniteInitialState { index } => {
                write!(f, "initial state element {index} is not finite")
            }
            PlantError::NonFiniteState { time } => {
                write!(f, "the plant state became non-finite after t = {time} s")
            }
        }
    }
}

impl std::error::Error for PlantError {}

impl From<ParamsError> for PlantError {
    fn from(e: ParamsError) -> Self {
        PlantError::Params(e)
    }
}

/// The simulated vehicle.
#[derive(Debug, Clone)]
pub struct Plant {
    model: Model,
    config: PlantConfig,
    current_world: [f64; 3],
    max_thrust: f64,
    rotor_coefficient: f64,
    time_constant: f64,
    height: f64,
    power: PowerModel,
    y: [f64; N],
    thrust: [f64; 6],
    time: f64,
    noise: Option<(SensorNoise, NoiseSource)>,
    current_process: Option<CurrentProcess>,
}

fn config_error(field: &'static str, reason: impl Into<String>) -> PlantError {
    PlantError::Config {
        field,
        reason: reason.into(),
    }
}

impl Plant {
    /// A plant at `initial_state` (η; ν) with the rotors at rest.
    pub fn new(
        params: &VehicleParams,
        config: PlantConfig,
        initial_state: [f64; 12],
    ) -> Result<Plant, PlantError> {
        let model = Model::plant(params)?;
        if !(config.step.is_finite() && config.step > 0.0) {
            return Err(config_error(
                "step",
                format!("must be positive and finite, got {}", config.step),
            ));
        }
        config
            .current
            .check()
            .map_err(|r| config_error("current", r))?;
        if let Some(n) = &config.noise {
            if (0..12).any(|i| !(n.std_dev(i).is_finite() && n.std_dev(i) >= 0.0)) {
                return Err(config_error(
                    "noise",
                    "standard deviations must be zero or positive and finite",
                ));
            }
        }
        if let Some(v) = &config.current_variation {
            v.validate()
                .map_err(|(f, m)| config_error("current_variation", format!("{f}: {m}")))?;
        }
        if let Some(t) = &config.stuck_thruster {
            t.validate()
                .map_err(|(f, m)| config_error("stuck_thruster", format!("{f}: {m}")))?;
        }
        if let Some(index) = initial_state.iter().position(|v| !v.is_finite()) {
            return Err(PlantError::NonFiniteInitialState { index });
        }
        let mut y = [0.0; N];
        y[..12].copy_from_slice(&initial_state);
        Ok(Plant {
            current_world: config.current.velocity_world(),
            max_thrust: params.thrusters.max_thrust,
            rotor_coefficient: params.thrusters.rotor_coefficient,
            time_constant: params.thrusters.time_constant,
            height: params.dimensions.height,
            power: *model.power(),
            model,
            noise: config.noise.map(|n| (n, NoiseSource::new(n.seed))),
            current_process: config
                .current_variation
                .map(|v| CurrentProcess::new(v, config.current)),
            config,
            y,
            thrust: [0.0; 6],
            time: 0.0,
        })
    }

    /// One fixed step of `config.step` with the thrust command `cmd` [N] held.
    pub fn step(&mut self, cmd: &[f64; 6]) -> Result<CommandFlags, PlantError> {
        self.integrate(cmd, self.config.step)
    }

    /// Hold `cmd` for `duration` seconds (zero-order hold): whole fixed steps, then one
    /// shorter step for any remainder, so the plant's time advances by exactly `duration`.
    pub fn advance(&mut self, cmd: &[f64; 6], duration: f64) -> Result<CommandFlags, PlantError> {
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(config_error(
                "duration",
                format!("must be zero or positive and finite, got {duration}"),
            ));
        }
        let h = self.config.step;
        let start = self.time;
        let whole = (duration / h + 1e-9).floor();
        let mut flags = CommandFlags::default();
        for _ in 0..whole as u64 {
            flags.merge(&self.integrate(cmd, h)?);
        }
        let rest = duration - whole * h;
        if rest > 1e-9 * h {
            flags.merge(&self.integrate(cmd, rest)?);
        }
        self.time = start + duration; // not the rounded sum of the steps
        Ok(flags)
    }

    fn integrate(&mut self, cmd: &[f64; 6], h: f64) -> Result<CommandFlags, PlantError> {
        let (mut cmd, flags) = sanitize(cmd, self.max_thrust);
        if let Some(stuck) = &self.config.stuck_thruster {
            stuck.apply(&mut cmd, self.time, self.max_thrust);
        }
        let lag = self.config.thruster_lag;
        let c_t = self.rotor_coefficient;
        let omega_cmd = cmd.map(|f| rotor_speed_command(f, c_t));
        if !lag {
            self.y[12..18].copy_from_slice(&omega_cmd);
        }
        let next = uuv::rk4::step_with(&self.y, h, |y| self.derivative(y, &cmd, &omega_cmd));
        if next.iter().any(|v| !v.is_finite()) {
            return Err(PlantError::NonFiniteState { time: self.time });
        }
        self.y = next;
        self.thrust = if lag {
            core::array::from_fn(|j| rotor_thrust(self.y[12 + j], c_t))
        } else {
            cmd
        };
        self.time += h;
        if let Some(process) = &mut self.current_process {
            self.current_world = process.advance(h);
        } else if let Some(turn) = &self.config.current_turn {
            self.current_world = turn.at(&self.config.current, self.time).velocity_world();
        }
        Ok(flags)
    }

    /// d/dt [ζ; ω_rotor; E].
    #[inline(always)]
    fn derivative(&self, y: &[f64; N], cmd: &[f64; 6], omega_cmd: &[f64; 6]) -> [f64; N] {
        let mut zeta = [0.0; 12];
        zeta.copy_from_slice(&y[..12]);
        let thrust: [f64; 6] = if self.config.thruster_lag {
            core::array::from_fn(|j| rotor_thrust(y[12 + j], self.rotor_coefficient))
        } else {
            *cmd
        };
        let submerged = if self.config.partial_submersion {
            buoyancy::submerged_fraction(zeta[2], self.height)
        } else {
            1.0
        };
        let xdot =
            self.model
                .state_derivative_submerged(&zeta, &thrust, &self.current_world, submerged);
        let mut d = [0.0; N];
        d[..12].copy_from_slice(&xdot);
        if self.config.thruster_lag {
            for j in 0..6 {
                d[12 + j] = (omega_cmd[j] - y[12 + j]) / self.time_constant;
            }
        }
        d[18] = total_power(&self.power, &thrust); // Eq. 35, from the actual thrust
        d
    }

    /// ζ = [η; ν]: pose in {I} (ZYX Euler) and body twist.
    pub fn state(&self) -> [f64; 12] {
        core::array::from_fn(|i| self.y[i])
    }

    /// The state as the controller sees it: with sensor noise if configured.
    pub fn measured_state(&mut self) -> [f64; 12] {
        let mut s = self.state();
        if let Some((n, source)) = &mut self.noise {
            for (i, v) in s.iter_mut().enumerate() {
                *v += n.std_dev(i) * source.normal();
            }
        }
        s
    }

    /// Rotor angular velocities [rad/s].
    pub fn rotor_speeds(&self) -> [f64; 6] {
        core::array::from_fn(|j| self.y[12 + j])
    }

    /// The thrust the thrusters actually give now [N].
    pub fn thrust(&self) -> [f64; 6] {
        self.thrust
    }

    /// Thruster energy drawn so far [J] (Eq. 34–35 integrated with the actual thrust).
    pub fn energy_j(&self) -> f64 {
        self.y[18]
    }

    /// Thruster energy drawn so far [Wh].
    pub fn energy_wh(&self) -> f64 {
        self.y[18] / JOULES_PER_WH
    }

    /// Simulated time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Linear velocity in {I}: R_bᴵ v [m/s].
    pub fn velocity_world(&self) -> [f64; 3] {
        uuv::kinematics::world_velocity(&self.state())
    }

    /// The current in {I} now [m/s].
    pub fn current_world(&self) -> [f64; 3] {
        self.current_world
    }

    /// The plant's vehicle model (full M_A, exact |x|).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The configuration it was built with.
    pub fn config(&self) -> &PlantConfig {
        &self.config
    }
}
