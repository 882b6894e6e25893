//! What the node asks of a controller, and a stand-in until `mpc::Controller` is plugged in.

use mpc::ReferenceSource;
use nalgebra::{Matrix6, Vector6};
use rosmsg::unwrap_near;
use std::time::Instant;
use uuv::kinematics::{rotate_back, Attitude};
use uuv::{Model, ParamsError, VehicleParams};

/// One command with what the node reports about it.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrustCommand {
    /// f_T, one thrust per thruster [N].
    pub thrust: [f64; 6],
    /// The target the law steered to (its reference sample, yaw in the state's branch).
    pub target: [f64; 12],
    /// The solver's status in a word or two (e.g. `solved`, `max-iterations`).
    pub status: String,
    /// Solver iterations.
    pub iterations: usize,
    /// Wall time of the solve [µs].
    pub solve_time_us: f64,
    /// The controller's p(f_T, ν) = f_Tᵀ B_Tᵀ ν (Eq. 20) [W].
    pub system_power_w: f64,
    /// The controller's own check that `thrust` is finite and within its bounds.
    pub finite_and_bounded: bool,
    /// Solves that reached their deadline (`solver.max_time_ms`) since the law started.
    pub solver_deadlines_missed: u64,
    /// The law's estimate of the world-frame current and its standard deviations [m/s]
    /// (none without an estimator).
    pub current_estimate: Option<([f64; 3], [f64; 3])>,
}

/// A control law the node runs once per cycle: `mpc::Controller` behind an adapter, or
/// [`StandIn`].
pub trait ControlLaw: Send {
    /// The command for the measured `state` ζ at time `t` on the clock of `reference`; the
    /// law samples the reference itself.
    fn step(&mut self, state: &[f64; 12], t: f64, reference: &dyn ReferenceSource)
        -> ThrustCommand;

    /// The control period the law was built for [s], if it has one (the MPC's shooting
    /// interval is 1/R_c); the node refuses to run at another rate.
    fn interval(&self) -> Option<f64> {
        None
    }

    /// A name for diagnostics and logs.
    fn name(&self) -> &str;

    /// Plan in this known world-frame current (m/s) from now on; laws without a model of
    /// the sea ignore it.
    fn set_known_current(&mut self, _current: [f64; 3]) {}
}

/// Gains of [`StandIn`]: body-frame PD on pose and twist.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandInGains {
    /// On the pose error [x y z in body axes, φ θ ψ] [N/m, N m/rad].
    pub proportional: [f64; 6],
    /// On the twist error [N/(m/s), N m/(rad/s)].
    pub derivative: [f64; 6],
    /// Bound on each thrust [N] (the MPC's ±800 N).
    pub max_thrust: f64,
}

impl Default for StandInGains {
    fn default() -> Self {
        StandInGains {
            proportional: [400.0, 400.0, 1200.0, 800.0, 800.0, 600.0],
            derivative: [1500.0, 1500.0, 3000.0, 800.0, 800.0, 800.0],
            max_thrust: 800.0,
        }
    }
}

/// A deterministic, stateless stand-in for the MPC: τ = K_p e + K_d (ν_d − ν) − g(η) (the
/// restoring wrench cancelled), f_T = B_T⁻¹ τ clipped to ±`max_thrust`. Good enough to hold
/// station and follow a slow path; it exists to test the node, not to be compared with the
/// paper.
#[derive(Debug, Clone)]
pub struct StandIn {
    model: Model,
    allocation_inverse: Matrix6<f64>,
    gains: StandInGains,
}

/// Why the stand-in cannot be built.
#[derive(Debug, Clone, PartialEq)]
pub enum StandInError {
    /// The vehicle parameters are invalid.
    Params(ParamsError),
    /// B_T has no inverse.
    SingularAllocation,
}

impl core::fmt::Display for StandInError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            StandInError::Params(e) => write!(f, "{e}"),
            StandInError::SingularAllocation => {
                f.write_str("the thruster allocation matrix B_T is singular")
            }
        }
    }
}

impl std::error::Error for StandInError {}

impl StandIn {
    /// The stand-in for `params` with `gains`.
    pub fn new(params: &VehicleParams, gains: StandInGains) -> Result<StandIn, StandInError> {
        let model = Model::controller(params).map_err(StandInError::Params)?;
        let allocation_inverse = model
            .allocation()
            .try_inverse()
            .ok_or(StandInError::SingularAllocation)?;
        Ok(StandIn {
            model,
            allocation_inverse,
            gains,
        })
    }

    /// The thrust (before timing and bookkeeping) for `state` and `target`.
    pub fn thrust(&self, state: &[f64; 12], target: &[f64; 12]) -> [f64; 6] {
        let att = Attitude::new(&[state[3], state[4], state[5]]);
        let world_error = [
            target[0] - state[0],
            target[1] - state[1],
            target[2] - state[2],
        ];
        let body_error = rotate_back(&att.rotation(), &world_error);
        let restoring = self.model.restoring(&att, 1.0);
        let g = &self.gains;
        let mut tau = Vector6::zeros();
        for i in 0..6 {
            let pose_error = if i < 3 {
                body_error[i]
            } else {
                target[i] - state[i]
            };
            tau[i] = g.proportional[i] * pose_error
                + g.derivative[i] * (target[6 + i] - state[6 + i])
                - restoring[i];
        }
        let f = self.allocation_inverse * tau;
        core::array::from_fn(|j| {
            if f[j].is_finite() {
                f[j].clamp(-g.max_thrust, g.max_thrust)
            } else {
                0.0
            }
        })
    }

    /// p(f_T, ν) = (B_T f_T) · ν (Eq. 20).
    pub fn system_power(&self, thrust: &[f64; 6], state: &[f64; 12]) -> f64 {
        let tau = self.model.thrust_wrench(thrust);
        (0..6).map(|i| tau[i] * state[6 + i]).sum()
    }
}

impl ControlLaw for StandIn {
    /// Steers to the reference at `t` (no lookahead), its yaw unwrapped near the state's.
    fn step(
        &mut self,
        state: &[f64; 12],
        t: f64,
        reference: &dyn ReferenceSource,
    ) -> ThrustCommand {
        let started = Instant::now();
        let mut target = reference.reference(t);
        target[5] = unwrap_near(target[5], state[5]);
        let thrust = self.thrust(state, &target);
        let solve_time_us = started.elapsed().as_secs_f64() * 1e6;
        ThrustCommand {
            thrust,
            target,
            status: "stand-in".into(),
            iterations: 0,
            solve_time_us,
            system_power_w: self.system_power(&thrust, state),
            finite_and_bounded: thrust
                .iter()
                .all(|f| f.is_finite() && f.abs() <= self.gains.max_thrust),
            solver_deadlines_missed: 0,
            current_estimate: None,
        }
    }

    fn name(&self) -> &str {
        "stand-in (PD + restoring feed-forward)"
    }
}

/// The MPC controller behind the node's control-law interface.
pub struct MpcLaw {
    controller: mpc::Controller,
    name: String,
    deadlines_missed: u64,
}

impl MpcLaw {
    /// Wrap a controller.
    pub fn new(controller: mpc::Controller) -> Self {
        let name = controller.config().variant.name().to_string();
        MpcLaw {
            controller,
            name,
            deadlines_missed: 0,
        }
    }
}

impl ControlLaw for MpcLaw {
    fn step(
        &mut self,
        state: &[f64; 12],
        t: f64,
        reference: &dyn ReferenceSource,
    ) -> ThrustCommand {
        let c = self.controller.step(state, t, reference);
        let d = &c.diagnostics;
        self.deadlines_missed += u64::from(d.deadline_missed);
        let status = match (d.status, d.solver_status) {
            (mpc::StepStatus::Solved, _) => "solved".to_string(),
            (mpc::StepStatus::DeadlineIterate, _) => "deadline-iterate".to_string(),
            (mpc::StepStatus::RejectedInput, _) => "rejected-input".to_string(),
            (mpc::StepStatus::Failed, Some(s)) => format!("failed-{s}"),
            (mpc::StepStatus::Failed, None) => "failed".to_string(),
        };
        ThrustCommand {
            thrust: c.thrust,
            target: c.target,
            status,
            iterations: d.iterations,
            solve_time_us: d.solve_time_us,
            system_power_w: d.system_power_w,
            // Algorithm 5 may relax the bound up to the hardware limit; the command is within
            // the bound of the problem it came from.
            finite_and_bounded: c
                .thrust
                .iter()
                .all(|f| f.is_finite() && f.abs() <= d.thrust_bound + 1e-9),
            solver_deadlines_missed: self.deadlines_missed,
            current_estimate: self
                .controller
                .estimate()
                .map(|e| (e.current_world, e.current_std)),
        }
    }

    fn interval(&self) -> Option<f64> {
        Some(self.controller.interval())
    }

    fn name(&self) -> &str {
        &self.name
    }

    fn set_known_current(&mut self, current: [f64; 3]) {
        // the controller was built, so its model's B_T is invertible: this cannot fail
        let _ = self.controller.set_known_current(Some(current));
    }
}
