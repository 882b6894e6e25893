//! `Controller::step(measured state, time, reference source) -> Command`: one MPC step that
//! samples its own reference (lookahead, preview), with the warm start of Algorithm 6, the
//! failure handling of Algorithm 5, a deadline on each solve (`solver.max_time_ms`), and a
//! command that is always finite and within the thruster limits.

use ocp::{SolveInfo, Status};
use serde::Serialize;
use uuv::{Model, VehicleParams};

use crate::config::{ControllerConfig, Fallback};
use crate::mpc_solver::{MpcError, MpcSolver, WarmStart};
use crate::reference::{ReferenceSampler, ReferenceSource, Target};
use crate::sea::Sea;
use uuv::{NU, NX};

/// Where the command of a step came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CommandSource {
    /// f_T(0) of this step's solution.
    Solution,
    /// f_T(k) of the last successful plan, k steps after it was made (Algorithm 5's fallback).
    PreviousPlan(usize),
    /// Zero thrust: no plan left.
    Zero,
}

/// How a step went.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StepStatus {
    /// The solver succeeded.
    Solved,
    /// The solver failed; Algorithm 5 acted and a fallback command was sent.
    Failed,
    /// The solve reached its deadline (`solver.max_time_ms`) before converging; its best
    /// iterate was feasible and its plan was used.
    DeadlineIterate,
    /// The measured state or the reference was not finite (or the wrong size); never solved.
    RejectedInput,
}

/// What Algorithm 5 did after a failed solve, for the next one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureAction {
    /// Out of iterations: the iteration limit grows by `failure.max_iter_step`.
    RaiseIterationLimit,
    /// Locally infeasible: the bounds are relaxed by `failure.relax_factor`.
    RelaxBounds,
    /// Any other failure (out of time with an infeasible best iterate, a numerical or an
    /// evaluation error): the next solve starts cold.
    ColdStart,
}

/// Diagnostics of one step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Diagnostics {
    /// How the step went.
    pub status: StepStatus,
    /// The solver's status (none if the input was rejected).
    pub solver_status: Option<Status>,
    /// Interior-point iterations.
    pub iterations: usize,
    /// Wall time of the solve (µs).
    pub solve_time_us: f64,
    /// Objective of the returned solution (NaN if rejected).
    pub predicted_cost: f64,
    /// p(f_T, ν) of the command at the measured twist (Eq. 20), W.
    pub system_power_w: f64,
    /// Largest |p(f_T(k), ν(k))| over the planned horizon, W (NaN without a plan).
    pub planned_power_max_w: f64,
    /// Whether this step's problem had relaxed bounds (Algorithm 5).
    pub bounds_relaxed: bool,
    /// The thrust bound of this step's problem (N).
    pub thrust_bound: f64,
    /// Consecutive failed steps, this one included.
    pub consecutive_failures: usize,
    /// Where the command came from.
    pub source: CommandSource,
    /// Whether the plan reaches the study's system-power bound p_max (within 1 W), whether or
    /// not this variant constrains p (false without a plan).
    pub power_bound_reached: bool,
    /// The iteration limit of this step's solve (Algorithm 5 may have raised it).
    pub max_iter: usize,
    /// Whether the solve took at least its deadline (`solver.max_time_ms`).
    pub deadline_missed: bool,
    /// What Algorithm 5 did after this step's failed solve (none without one).
    pub failure_action: Option<FailureAction>,
    /// The estimator's world-frame current (m/s; NaN without an estimator).
    pub current_estimate_mps: [f64; 3],
}

/// What a step returns.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Command {
    /// Thrust of each thruster (N): finite and within ±the hardware limit, always.
    pub thrust: [f64; NU],
    /// The target of stage 0 the controller steered to (its reference sample at t + lookahead).
    pub target: [f64; NX],
    /// How it was obtained.
    pub diagnostics: Diagnostics,
}

/// A model-predictive controller of the study.
#[derive(Clone, Debug)]
pub struct Controller {
    config: ControllerConfig,
    mpc: MpcSolver,
    sampler: ReferenceSampler,
    base_thrust_bound: f64,
    hardware_limit: f64,
    thrust_bound: f64,
    state_relax: f64,
    max_iter: usize,
    consecutive_failures: usize,
    /// The last successful plan f_T(0..N_p) and how many steps ago it was made.
    plan: Vec<[f64; NU]>,
    plan_age: Option<usize>,
    last_command: [f64; NU],
    solved_once: bool,
    /// The estimator, if the configuration enables it.
    sea: Option<Sea>,
}

impl Controller {
    /// Build a controller (its solver's memory is allocated here).
    pub fn new(config: ControllerConfig, params: &VehicleParams) -> Result<Self, MpcError> {
        config
            .validate()
            .map_err(|(field, message)| MpcError::Config(field, message))?;
        let model = Model::controller(params).map_err(|e| MpcError::Vehicle(e.to_string()))?;
        let sea = Sea::new(&config.estimator, &model)?;
        let mpc = MpcSolver::new(model, config.formulation(), config.settings())?;
        let np = config.horizon.prediction;
        Ok(Controller {
            base_thrust_bound: config.constraints.thrust_bound,
            hardware_limit: config.constraints.thrust_hardware_limit,
            thrust_bound: config.constraints.thrust_bound,
            state_relax: 1.0,
            max_iter: config.solver.max_iter,
            consecutive_failures: 0,
            plan: vec![[0.0; NU]; np],
            plan_age: None,
            last_command: [0.0; NU],
            solved_once: false,
            sea,
            mpc,
            sampler: ReferenceSampler::new(&config),
            config,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The control interval Δt = 1/R_c (s).
    pub fn interval(&self) -> f64 {
        self.config.interval()
    }

    /// Number of per-stage targets a preview step takes (N_p + 1).
    pub fn preview_len(&self) -> usize {
        self.config.horizon.prediction + 1
    }

    /// The underlying MPC solver (its last solution, for logging).
    pub fn mpc(&self) -> &MpcSolver {
        &self.mpc
    }

    /// Forget everything learnt so far (plan, warm start, relaxation).
    pub fn reset(&mut self) {
        self.mpc.reset();
        self.thrust_bound = self.base_thrust_bound;
        self.state_relax = 1.0;
        self.max_iter = self.config.solver.max_iter;
        self.consecutive_failures = 0;
        self.plan_age = None;
        self.last_command = [0.0; NU];
        self.solved_once = false;
        if let Some(sea) = &mut self.sea {
            sea.reset();
        }
    }

    /// One control step at `t` (s since the reference started): with an estimator, the
    /// measurement filtered and the estimated disturbance put into the model's prediction;
    /// the reference sampled as the configuration says (t + lookahead; one target, or one
    /// per shooting node); then [`Controller::step_to`]. The simulator's closed loop and the
    /// ROS 2 node both call this.
    pub fn step(
        &mut self,
        measured: &[f64; NX],
        t: f64,
        reference: &dyn ReferenceSource,
    ) -> Command {
        let last = self.last_command;
        let observation = self.sea.as_mut().map(|s| s.observe(measured, t, &last));
        let state = observation.map_or(*measured, |o| o.state);
        if let Some(o) = &observation {
            let disturbance = Some(o.disturbance_thrust);
            self.mpc.nlp_mut().set_disturbance_thrust(disturbance);
        }
        let mut sampler = std::mem::replace(&mut self.sampler, ReferenceSampler::EMPTY);
        let target = sampler.sample(reference, t, state[5]);
        if let Some(sea) = &self.sea {
            let holding = sea.holding_thrust(&target.first());
            self.mpc.nlp_mut().set_thrust_target(holding);
        }
        let mut command = self.step_to(&state, target);
        self.sampler = sampler;
        if let Some(o) = observation {
            command.diagnostics.current_estimate_mps = o.estimate.current_world;
        }
        command
    }

    /// Plan in a known world-frame current (m/s) from the next step on, in place of the
    /// estimator's (or of still water without one); none: back to the estimate. A
    /// non-finite current is ignored.
    pub fn set_known_current(&mut self, current: Option<[f64; 3]>) -> Result<(), MpcError> {
        match (&mut self.sea, current) {
            (Some(sea), c) => sea.set_known_current(c),
            (None, Some(c)) if c.iter().all(|v| v.is_finite()) => {
                self.sea = Some(Sea::told(self.mpc.nlp().model(), c)?);
            }
            (None, _) => {}
        }
        Ok(())
    }

    /// The disturbance thrust the model carries in this step's prediction (none in still
    /// water).
    pub fn disturbance_thrust(&self) -> Option<[f64; NU]> {
        self.mpc.nlp().disturbance_thrust()
    }

    /// The estimator's latest estimate (none without an estimator, or before a step).
    pub fn estimate(&self) -> Option<estimate::Estimate> {
        self.sea.as_ref().and_then(|s| s.latest())
    }

    /// One control step to an explicit target (as the IPOPT fixtures and the solver bench pose
    /// it); the caller decides what the controller sees.
    pub fn step_to(&mut self, measured: &[f64; NX], target: Target<'_>) -> Command {
        let valid = measured.iter().all(|v| v.is_finite())
            && match target {
                Target::Constant(t) => t.iter().all(|v| v.is_finite()),
                Target::Preview(ts) => {
                    ts.len() == self.preview_len() && ts.iter().flatten().all(|v| v.is_finite())
                }
            };
        if !valid {
            return self.fallback(StepStatus::RejectedInput, None, measured, target.first());
        }
        let relaxed = self.state_relax > 1.0 || self.thrust_bound > self.base_thrust_bound;
        {
            let last = self.last_command;
            let (relax, bound) = (self.state_relax, self.thrust_bound);
            let nlp = self.mpc.nlp_mut();
            nlp.set_initial_state(measured);
            match target {
                Target::Constant(t) => nlp.set_constant_target(t),
                Target::Preview(ts) => {
                    for (k, t) in ts.iter().enumerate() {
                        nlp.set_stage_target(k, t);
                    }
                }
            }
            nlp.set_previous_thrust(&last);
            nlp.set_relaxation(relax, bound);
        }
        let warm = if self.solved_once {
            self.config.warm_start()
        } else {
            WarmStart::Cold
        };
        let max_iter = self.max_iter;
        let info = self.mpc.solve(warm);
        let solve_time_us = info.timing.total * 1e6;
        let deadline_missed = info.timing.total >= self.mpc.solver().settings().max_time;
        // A solve stopped by its deadline keeps its best iterate if that is feasible.
        let late = info.status == Status::MaxTime
            || (info.status == Status::AcceptableSolved && deadline_missed);
        let feasible = info.status.is_success()
            || info.residuals.primal <= self.mpc.solver().settings().constr_viol_tol;
        let step_status = if late && feasible {
            StepStatus::DeadlineIterate
        } else if info.status.is_success() || info.status == Status::RealTimeStep {
            StepStatus::Solved
        } else {
            let action = self.on_failure(info.status);
            let mut cmd = self.fallback(StepStatus::Failed, Some(&info), measured, target.first());
            cmd.diagnostics.max_iter = max_iter;
            cmd.diagnostics.deadline_missed = deadline_missed;
            cmd.diagnostics.failure_action = Some(action);
            return cmd;
        };
        // Success: store the plan, restore the original bounds and iteration limit.
        let (np, nc) = (self.config.horizon.prediction, self.config.horizon.control);
        let mut planned_power_max = 0.0f64;
        for k in 0..np {
            let f = self.mpc.thrust(k.min(nc - 1));
            self.plan[k] = self.sanitize(&f);
            let nu = self.mpc.predicted_state(k);
            planned_power_max =
                planned_power_max.max(self.mpc.nlp().system_power(&f, &nu[6..]).abs());
        }
        self.plan_age = Some(0);
        self.solved_once = true;
        self.consecutive_failures = 0;
        let bound_used = self.thrust_bound;
        if relaxed || self.max_iter != self.config.solver.max_iter {
            self.restore();
        }
        let thrust = self.plan[0];
        self.last_command = thrust;
        Command {
            thrust,
            target: target.first(),
            diagnostics: Diagnostics {
                status: step_status,
                solver_status: Some(info.status),
                iterations: info.iterations,
                solve_time_us,
                predicted_cost: info.objective,
                system_power_w: self.mpc.nlp().system_power(&thrust, &measured[6..]),
                planned_power_max_w: planned_power_max,
                bounds_relaxed: relaxed,
                thrust_bound: bound_used,
                consecutive_failures: 0,
                source: CommandSource::Solution,
                power_bound_reached: planned_power_max >= self.config.constraints.power_max - 1.0,
                max_iter,
                deadline_missed,
                failure_action: None,
                current_estimate_mps: [f64::NAN; 3],
            },
        }
    }

    /// Algorithm 5 after a failed solve. Out of time is not out of iterations: more
    /// iterations would not fit the deadline, so it starts cold like the other failures.
    fn on_failure(&mut self, status: Status) -> FailureAction {
        self.consecutive_failures += 1;
        let f = &self.config.failure;
        match status {
            Status::MaxIterations => {
                self.max_iter = (self.config.solver.max_iter
                    + f.max_iter_step * self.consecutive_failures)
                    .min(f.max_iter_cap);
                let mut s = self.mpc.solver().settings().clone();
                s.max_iter = self.max_iter;
                // The settings were validated when built; changing max_iter keeps them valid.
                let _ = self.mpc.solver_mut().set_settings(s);
                FailureAction::RaiseIterationLimit
            }
            Status::LocallyInfeasible => {
                self.state_relax = (self.state_relax * f.relax_factor).min(f.state_relax_cap);
                self.thrust_bound = (self.thrust_bound * f.relax_factor).min(self.hardware_limit);
                self.mpc.reset();
                FailureAction::RelaxBounds
            }
            _ => {
                self.mpc.reset();
                FailureAction::ColdStart
            }
        }
    }

    fn restore(&mut self) {
        self.state_relax = 1.0;
        self.thrust_bound = self.base_thrust_bound;
        if self.max_iter != self.config.solver.max_iter {
            self.max_iter = self.config.solver.max_iter;
            let mut s = self.mpc.solver().settings().clone();
            s.max_iter = self.max_iter;
            let _ = self.mpc.solver_mut().set_settings(s);
        }
    }

    /// The safe command of a step without a usable solution (`solve`, if the solver ran):
    /// with `failure.fallback = "shifted-plan"` the previous plan while it lasts, else (and
    /// always with `"zero"`) zero thrust.
    fn fallback(
        &mut self,
        status: StepStatus,
        solve: Option<&SolveInfo>,
        measured: &[f64; NX],
        target: [f64; NX],
    ) -> Command {
        let shifted = self.config.failure.fallback == Fallback::ShiftedPlan;
        let (thrust, source) = match self.plan_age {
            Some(age) if shifted && self.plan_stage(age + 1) < self.plan.len() => {
                self.plan_age = Some(age + 1);
                let stage = self.plan_stage(age + 1);
                (self.plan[stage], CommandSource::PreviousPlan(age + 1))
            }
            _ => {
                self.plan_age = None;
                ([0.0; NU], CommandSource::Zero)
            }
        };
        let thrust = self.sanitize(&thrust);
        self.last_command = thrust;
        let nu: [f64; 6] = core::array::from_fn(|i| {
            if measured[6 + i].is_finite() {
                measured[6 + i]
            } else {
                0.0
            }
        });
        Command {
            thrust,
            target,
            diagnostics: Diagnostics {
                status,
                solver_status: solve.map(|s| s.status),
                iterations: solve.map_or(0, |s| s.iterations),
                solve_time_us: solve.map_or(0.0, |s| s.timing.total * 1e6),
                predicted_cost: solve.map_or(f64::NAN, |s| s.objective),
                system_power_w: self.mpc.nlp().system_power(&thrust, &nu),
                planned_power_max_w: f64::NAN,
                bounds_relaxed: self.state_relax > 1.0
                    || self.thrust_bound > self.base_thrust_bound,
                thrust_bound: self.thrust_bound,
                consecutive_failures: self.consecutive_failures,
                source,
                power_bound_reached: false,
                max_iter: self.max_iter,
                deadline_missed: false,
                failure_action: None,
                current_estimate_mps: [f64::NAN; 3],
            },
        }
    }

    /// The stage of the last plan that `steps` control periods after it was made fall in
    /// (`steps` itself on a uniform grid).
    fn plan_stage(&self, steps: usize) -> usize {
        let form = self.mpc.nlp().formulation();
        match form.stage_interval {
            None => steps,
            Some(_) => (0..=form.prediction_horizon)
                .take_while(|&k| form.node_time(k) <= steps as f64 * form.interval + 1e-9)
                .last()
                .unwrap_or(0),
        }
    }

    /// Finite and within ±min(thrust bound in use, hardware limit).
    fn sanitize(&self, f: &[f64; NU]) -> [f64; NU] {
        let lim = self.thrust_bound.min(self.hardware_limit);
        core::array::from_fn(|i| {
            if f[i].is_finite() {
                f[i].clamp(-lim, lim)
            } else {
                0.0
            }
        })
    }
}
