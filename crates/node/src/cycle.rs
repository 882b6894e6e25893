//! One control cycle without any DDS: take the freshest state, steer to the target, and turn
//! the result into what is published. Never returns a command that is not finite or beyond
//! the thrusters' limit; with no fresh state it commands zero thrust.

use crate::control::{ControlLaw, ThrustCommand};
use crate::state_gate::StateSample;
use mpc::ReferenceSource;
use std::time::{Duration, Instant};
use uuv::power::{total_power, PowerModel, JOULES_PER_WH};
use uuv::thruster::rotor_speed_command;
use uuv::{Model, ParamsError, VehicleParams};

/// Why a cycle commanded what it did.
#[derive(Debug, Clone, PartialEq)]
pub enum Condition {
    /// The law's command from a fresh state.
    Tracking,
    /// No state accepted yet: zero thrust.
    NoState,
    /// The newest state is older than the timeout: zero thrust.
    Stale {
        /// Its age at this cycle [s].
        age_s: f64,
    },
    /// The law returned a non-finite command: zero thrust.
    NonFiniteCommand,
    /// The node is shutting down: zero thrust.
    ShutDown,
}

impl Condition {
    /// True when the thrust is the zero fallback.
    pub fn is_zero_thrust(&self) -> bool {
        !matches!(self, Condition::Tracking)
    }
}

/// What one cycle produced.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleResult {
    /// Why.
    pub condition: Condition,
    /// f_T as sent [N].
    pub thrust: [f64; 6],
    /// ω = sign(f)·√(|f|/C_T) for each thruster [rad/s] (UUV Simulator's convention).
    pub rotor_speed: [f64; 6],
    /// B_T f_T in the body frame [N, N m].
    pub wrench: [f64; 6],
    /// The law's report, when it ran.
    pub command: Option<ThrustCommand>,
    /// The state used (when tracking).
    pub state: Option<StateSample>,
    /// The target the law steered to (without a fresh state: the reference at t).
    pub target: [f64; 12],
    /// p(f_T, ν) = (B_T f_T)·ν of the sent thrust at the measured twist [W] (0 without state).
    pub system_power_w: f64,
    /// Σ_j P_j(f_j) of the sent thrust (Eq. 35) [W].
    pub thruster_power_w: f64,
    /// Energy of the commands so far (each held over its period, Alg. 7) [Wh].
    pub energy_wh: f64,
    /// Thrusts the node clipped to the hardware limit.
    pub clipped: bool,
}

/// The law and the bookkeeping around it.
pub struct CycleCore {
    law: Box<dyn ControlLaw>,
    model: Model,
    power: PowerModel,
    rotor_coefficient: f64,
    max_thrust: f64,
    timeout: Duration,
    energy_j: f64,
    last: Option<(Instant, [f64; 6])>,
}

impl CycleCore {
    /// Run `law` for the vehicle `params`; states older than `timeout` are stale.
    pub fn new(
        law: Box<dyn ControlLaw>,
        params: &VehicleParams,
        timeout: Duration,
    ) -> Result<CycleCore, ParamsError> {
        let model = Model::controller(params)?;
        Ok(CycleCore {
            law,
            power: *model.power(),
            model,
            rotor_coefficient: params.thrusters.rotor_coefficient,
            max_thrust: params.thrusters.max_thrust,
            timeout,
            energy_j: 0.0,
            last: None,
        })
    }

    /// The law's name.
    pub fn law_name(&self) -> &str {
        self.law.name()
    }

    /// Pass a known current from the inbox on to the law.
    pub fn take_current(&mut self, current: Option<[f64; 3]>) {
        if let Some(c) = current {
            self.law.set_known_current(c);
        }
    }

    /// The law's control period, if it has one.
    pub fn law_interval(&self) -> Option<f64> {
        self.law.interval()
    }

    /// One cycle at `now` with the newest accepted state and the reference at `t`.
    pub fn cycle(
        &mut self,
        now: Instant,
        state: Option<&StateSample>,
        t: f64,
        reference: &dyn ReferenceSource,
    ) -> CycleResult {
        let mut target = reference.reference(t);
        let fresh = match state {
            None => Err(Condition::NoState),
            Some(s) => {
                let age = now.saturating_duration_since(s.received);
                if age > self.timeout {
                    Err(Condition::Stale {
                        age_s: age.as_secs_f64(),
                    })
                } else {
                    Ok(s)
                }
            }
        };
        let (condition, thrust, command, used) = match fresh {
            Err(c) => (c, [0.0; 6], None, None),
            Ok(s) => {
                let cmd = self.law.step(&s.state, t, reference);
                target = cmd.target;
                if cmd.thrust.iter().all(|f| f.is_finite()) {
                    (Condition::Tracking, cmd.thrust, Some(cmd), Some(*s))
                } else {
                    (Condition::NonFiniteCommand, [0.0; 6], Some(cmd), Some(*s))
                }
            }
        };
        self.finish(now, condition, thrust, command, used, target)
    }

    /// The zero-thrust cycle of a shutdown.
    pub fn shut_down(&mut self, now: Instant, target: &[f64; 12]) -> CycleResult {
        self.finish(now, Condition::ShutDown, [0.0; 6], None, None, *target)
    }

    fn finish(
        &mut self,
        now: Instant,
        condition: Condition,
        thrust: [f64; 6],
        command: Option<ThrustCommand>,
        state: Option<StateSample>,
        target: [f64; 12],
    ) -> CycleResult {
        let max = self.max_thrust;
        let clipped = thrust.iter().any(|f| f.abs() > max);
        let thrust = thrust.map(|f| f.clamp(-max, max));
        // Alg. 7: the previous command was applied until now.
        if let Some((at, previous)) = self.last {
            let dt = now.saturating_duration_since(at).as_secs_f64();
            self.energy_j += total_power(&self.power, &previous) * dt;
        }
        self.last = Some((now, thrust));
        let wrench = self.model.thrust_wrench(&thrust);
        let system_power_w =
            state.map_or(0.0, |s| (0..6).map(|i| wrench[i] * s.state[6 + i]).sum());
        CycleResult {
            condition,
            rotor_speed: thrust.map(|f| rotor_speed_command(f, self.rotor_coefficient)),
            thrust,
            wrench,
            command,
            state,
            target,
            system_power_w,
            thruster_power_w: total_power(&self.power, &thrust),
            energy_wh: self.energy_j / JOULES_PER_WH,
            clipped,
        }
    }
}
