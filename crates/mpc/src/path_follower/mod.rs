//! EO-PF, the energy-optimal path follower: at each control instant, a receding horizon of the
//! plan's own problem ([`PathNlp`] with an open end) from the measured state and the vehicle's
//! progress σ (its projection on the path in the horizontal plane, as the rows that hold the
//! horizon's σ define it, searched near the last one and never moving back), its progress drawn
//! to a schedule — the plan's σ_plan(t + k h) when a plan is given, else its own ([`schedule`]:
//! the path at the cruise speed of least energy per metre within the cap and the time budget);
//! with a plan its depth is drawn to the plan's too, and the stages past the time budget pay
//! for every metre short of the path's end ([`crate::inspection::progress`]).
//! Energy, corridor, speed, heading and attitude limits are
//! the plan's, so what the closed loop spends can be set against the plan's bound.
//!
//! Each solve starts from the previous solution shifted by a stage ([`warm`]: the new last
//! state simulated, σ on the horizon's first stages re-timed from the vehicle's projection).
//!
//! Failure handling says what it does: a failed solve is tried again without the row that
//! keeps the vehicle within half a turn's radius inside a corner, then also without the one
//! that holds σ to its projection (the step is then logged as `bounds_relaxed`); if that
//! fails too, the previous solution's next thrust (shifted by the steps since it was made) is
//! sent while it lasts, then zero, and the next solve starts cold; a non-finite measurement is
//! never solved on. Every command is finite and within ±`inspection.thrust_bound_n`.

pub mod config;
pub mod schedule;
mod warm;

pub use config::{PathFollowerConfig, EO_PF_TOML};
pub use schedule::OwnSchedule;

use std::time::Instant;

use ocp::{Solver, Start, Status};
use trajectory::PathGeometry;
use uuv::power::PowerModel;
use uuv::{Model, VehicleParams, NU, NX};

use crate::controller::{Command, CommandSource, Diagnostics, StepStatus};
use crate::inspection::corridor::HeadingPointRule;
use crate::inspection::corridor::ProjectionRows;
use crate::inspection::path_nlp::{INPUTS, SIGMA, THRUST};
use crate::inspection::progress::END_MARGIN_M;
use crate::inspection::{Deadline, Guidance, PathNlp, Plan};
use crate::mpc_solver::MpcError;
use crate::sea::Sea;

/// The iteration limit of a cold solve (the first, or after a failure outlasting the horizon).
const COLD_ITERATIONS: usize = 300;

/// How far around the last progress the projection looks (m).
const PROJECTION_WINDOW_M: f64 = 2.0;

/// The path follower.
#[derive(Clone, Debug)]
pub struct PathFollower {
    config: PathFollowerConfig,
    geometry: PathGeometry,
    plan: Option<Plan>,
    /// The schedule without a plan.
    own: OwnSchedule,
    nlp: PathNlp,
    solver: Solver,
    model: Model,
    hover: [f64; NU],
    sigma: f64,
    has_solution: bool,
    /// The last successful solution's thrusts, and the steps since it was made.
    previous: Vec<[f64; NU]>,
    since_previous: usize,
    consecutive_failures: usize,
    /// The last successful solve's point, to warm-start from after a failure (shifted by the
    /// steps since); its buffers are reused, so keeping it allocates nothing after the first.
    last_good: Option<ocp::Iterate>,
    /// σ*_k of the step (a buffer reused from step to step).
    targets: Vec<f64>,
    /// The estimator, if the configuration enables it.
    sea: Option<Sea>,
    /// The last command sent (what the estimator's prediction applies).
    last_command: [f64; NU],
}

impl PathFollower {
    /// A follower of `geometry` for the vehicle `params` (its controllers' model), guided by
    /// `plan` if given.
    pub fn new(
        config: PathFollowerConfig,
        params: &VehicleParams,
        geometry: PathGeometry,
        plan: Option<Plan>,
    ) -> Result<PathFollower, MpcError> {
        config.validate().map_err(|(f, m)| MpcError::Config(f, m))?;
        if let Some(p) = &plan {
            if p.t.len() < 2 {
                return Err(MpcError::Config(
                    "plan".into(),
                    "a plan needs at least two stages".into(),
                ));
            }
            let early = config.guidance.finish_early_s;
            if early >= p.duration() {
                return Err(MpcError::Config(
                    "guidance.finish_early_s".into(),
                    format!(
                        "must be shorter than the plan ({} s), got {early} s",
                        p.duration()
                    ),
                ));
            }
        }
        let model = Model::controller(params).map_err(|e| MpcError::Vehicle(e.to_string()))?;
        let hover = model.hover_thrust().unwrap_or([0.0; NU]);
        let h = &config.horizon;
        let start = [0.0; NX];
        let mut nlp = config
            .cost
            .nlp(
                model.clone(),
                &PowerModel::from_params(params),
                geometry.clone(),
                &config.inspection,
                h.stages,
                h.stage_s,
                h.substeps,
                start,
                config.model.current_world_mps,
            )
            .open(h.first_corridor_stage);
        // The heading point one Newton step towards the 3-D projection (the plan's rule). The
        // first-order point was EO-PF's while the corridor began at stage 3 (the Newton step
        // went 3.1° off the path's heading then, docs/measurements/energy-optimal/water-frame);
        // with the corridor from stage 2, its warm start and the plan's lateral pull, the
        // first-order point took the closed loop 0.03° over the band at 0.5 m/s, the Newton
        // point kept it at 1.31° (docs/measurements/energy-optimal/lateral). A relaxed solve
        // (below) takes the first-order point (`PathNlp::set_heading_rule`).
        nlp.set_heading_rule(HeadingPointRule::Newton);
        nlp.narrow_heading_band(h.heading_margin_deg.to_radians());
        nlp.narrow_attitude_bound(h.roll_pitch_margin_deg.to_radians());
        // the schedule's σ* (and the plan's positions) are written in place at every step
        nlp.set_guidance(Some(Guidance {
            sigma: vec![0.0; h.stages + 1],
            weight: config.guidance.weight_w_per_m2,
            positions: Vec::with_capacity(h.stages + 1),
            normals: Vec::with_capacity(h.stages + 1),
            depth_weight: config.guidance.depth_weight_w_per_m2,
            lateral_weight: config.guidance.lateral_weight_w_per_m2,
        }));
        if let Some(first) = h.first_speed_stage {
            nlp.bound_speed_from(first);
        }
        let settings = ocp::Settings {
            tol: config.solver.tol,
            // the solver refuses an acceptable tolerance below `tol`: a looser `tol` loosens it
            acceptable_tol: config
                .solver
                .tol
                .max(ocp::Settings::default().acceptable_tol),
            max_iter: config.solver.max_iter,
            hessian: config.solver.hessian,
            mu_warm: config.solver.mu_warm,
            verbose: config.solver.verbose,
            ..ocp::Settings::default()
        };
        let solver = Solver::new(&nlp, settings).map_err(MpcError::Setup)?;
        let sea = Sea::new(&config.estimator, &model)?;
        let own = OwnSchedule::new(
            &model,
            geometry.length(),
            config.inspection.max_ground_speed_mps,
            config.inspection.time_budget_s,
        );
        Ok(PathFollower {
            config,
            geometry,
            plan,
            own,
            nlp,
            solver,
            model,
            hover,
            sigma: 0.0,
            has_solution: false,
            previous: Vec::new(),
            since_previous: 0,
            consecutive_failures: 0,
            last_good: None,
            targets: Vec::new(),
            sea,
            last_command: [0.0; NU],
        })
    }

    /// Its configuration.
    pub fn config(&self) -> &PathFollowerConfig {
        &self.config
    }

    /// The control period (s).
    pub fn interval(&self) -> f64 {
        self.config.horizon.stage_s
    }

    /// The vehicle's progress along the path as the follower sees it (m).
    pub fn progress(&self) -> f64 {
        self.sigma
    }

    /// Forget the run: progress 0, the next solve cold.
    pub fn reset(&mut self) {
        self.sigma = 0.0;
        self.has_solution = false;
        self.previous.clear();
        self.consecutive_failures = 0;
        self.last_good = None;
        self.last_command = [0.0; NU];
        if let Some(sea) = &mut self.sea {
            sea.reset();
        }
    }

    /// The plan's clock against the run's: the plan's schedule compressed to end
    /// `guidance.finish_early_s` (shorter than the plan, checked in [`PathFollower::new`]) before
    /// its own end; 1 without a plan.
    fn plan_time_scale(&self) -> f64 {
        let early = self.config.guidance.finish_early_s;
        self.plan
            .as_ref()
            .map_or(1.0, |p| p.duration() / (p.duration() - early))
    }

    /// σ* at time `t` (s since the start): the plan's schedule, else the own one
    /// ([`OwnSchedule`]: the path at the cruise speed of least energy per metre within the cap
    /// and the budget, reached from rest in [`schedule::RAMP_S`]).
    fn schedule(&self, t: f64) -> f64 {
        match &self.plan {
            Some(p) => p.sigma_at_time(t * self.plan_time_scale()),
            None => self.own.at(t),
        }
    }

    /// The command at `t` (s since the start) for the measured state.
    pub fn step(&mut self, measured: &[f64; NX], t: f64) -> Command {
        let command = match self.sea.as_mut() {
            None => self.step_from(measured, t),
            Some(sea) => {
                let o = sea.observe(measured, t, &self.last_command);
                if self.config.model.estimated_current {
                    let c = o.estimate.current_world;
                    let finite = c.iter().all(|v| v.is_finite());
                    self.nlp.set_current(if finite { c } else { [0.0; 3] });
                    self.nlp
                        .set_disturbance_thrust(Some(sea.bias_thrust(&o.estimate)));
                } else {
                    self.nlp.set_disturbance_thrust(Some(o.disturbance_thrust));
                }
                self.step_from(&o.state, t)
            }
        };
        self.last_command = command.thrust;
        command
    }

    /// [`PathFollower::step`] from the state to plan from (measured or filtered).
    fn step_from(&mut self, measured: &[f64; NX], t: f64) -> Command {
        let started = Instant::now();
        if !measured.iter().all(|v| v.is_finite()) || !t.is_finite() {
            return self.fallback(StepStatus::RejectedInput, None, 0, started, measured);
        }
        let p = [measured[0], measured[1], measured[2]];
        self.sigma = self
            .geometry
            .project_horizontal(&p, self.sigma, PROJECTION_WINDOW_M)
            .max(self.sigma);
        let (n, h) = (self.config.horizon.stages, self.config.horizon.stage_s);
        let mut targets = std::mem::take(&mut self.targets);
        targets.clear();
        targets.extend((0..=n).map(|k| self.schedule(t + k as f64 * h)));
        self.nlp.set_start(measured, self.sigma);
        let scale = self.plan_time_scale();
        if let Some(g) = self.nlp.guidance_mut() {
            g.sigma.copy_from_slice(&targets);
            g.positions.clear();
            g.normals.clear();
            if let (Some(plan), true) = (&self.plan, g.pulls_position()) {
                g.positions.extend((0..=n).map(|k| {
                    let x = plan.state_at_time((t + k as f64 * h) * scale);
                    [x[0], x[1], x[2]]
                }));
                let geometry = &self.geometry;
                g.normals
                    .extend(targets.iter().map(|&s| geometry.at(s).horizontal_normal()));
            }
        }
        self.nlp.set_deadline(self.deadline(t));
        let mut info = self.attempt(measured, &targets, t);
        let mut relaxed = false;
        // A vehicle pushed inside a corner (by a current its model does not know) may be where
        // the rows that hold σ to its projection cannot be met within the horizon's first
        // stages while the corridor, the speed and the heading at σ can: try again without the
        // inside-of-a-turn row, then without the lag row as well.
        for rows in [ProjectionRows::LagOnly, ProjectionRows::Neither] {
            if self.succeeded(&info) {
                break;
            }
            self.has_solution = false;
            self.nlp.set_projection_rows(rows);
            info = self.attempt(measured, &targets, t);
            relaxed = true;
        }
        self.nlp.set_projection_rows(ProjectionRows::Both);
        self.targets = targets;
        let thrust: [f64; NU] = core::array::from_fn(|j| self.solver.input(0)[j]);
        if !self.succeeded(&info) {
            self.has_solution = false;
            return self.fallback(
                StepStatus::Failed,
                Some(info.status),
                info.iterations,
                started,
                measured,
            );
        }
        self.has_solution = true;
        self.consecutive_failures = 0;
        match &mut self.last_good {
            Some(good) => good.clone_from(self.solver.iterate()),
            None => self.last_good = Some(self.solver.iterate().clone()),
        }
        self.previous.clear();
        for k in 0..n {
            let u = self.solver.input(k);
            self.previous.push(core::array::from_fn(|j| u[j]));
        }
        self.since_previous = 0;
        let mut command = self.command(
            thrust,
            CommandSource::Solution,
            StepStatus::Solved,
            Some(info.status),
            info.iterations,
            started,
            measured,
        );
        command.diagnostics.bounds_relaxed = relaxed;
        command
    }

    /// The time budget's penalty on the horizon's stages at or past it (none before the
    /// horizon reaches the budget, or without one).
    fn deadline(&self, t: f64) -> Option<Deadline> {
        let budget = self.config.inspection.time_budget_s?;
        let weight = self.config.guidance.deadline_w_per_m;
        let (n, h) = (self.config.horizon.stages, self.config.horizon.stage_s);
        let from = ((budget - t) / h).ceil().max(1.0);
        (weight > 0.0 && from <= n as f64).then(|| Deadline {
            from_stage: from as usize,
            sigma_min: self.geometry.length() - END_MARGIN_M,
            weight,
        })
    }

    /// Whether a solve succeeded with a finite first thrust.
    fn succeeded(&self, info: &ocp::SolveInfo) -> bool {
        info.status.is_success() && self.solver.input(0)[..NU].iter().all(|v| v.is_finite())
    }

    /// One solve from the best start there is: the previous solution shifted, else the last
    /// good point shifted by the steps since it was made, else a cold guess (with more
    /// iterations).
    fn attempt(&mut self, measured: &[f64; NX], targets: &[f64], t: f64) -> ocp::SolveInfo {
        let n = self.config.horizon.stages;
        let start = match (&self.last_good, self.has_solution) {
            (_, true) => {
                self.shift_warm_start();
                Start::WarmPrimalDual
            }
            // after a failure: the last good point, shifted by the steps since it was made
            (Some(good), false) if self.since_previous < n => {
                self.solver.iterate_mut().clone_from(good);
                for _ in 0..=self.since_previous {
                    self.solver.shift_stages();
                }
                Start::WarmPrimal
            }
            _ => {
                self.cold_guess(measured, targets, t);
                Start::Cold
            }
        };
        // a cold start (the first, or after a long failure) may take more iterations
        if start == Start::Cold {
            let mut settings = self.solver.settings().clone();
            settings.max_iter = COLD_ITERATIONS.max(self.config.solver.max_iter);
            let _ = self.solver.set_settings(settings);
        }
        let info = self.solver.solve(&self.nlp, start);
        if start == Start::Cold {
            let mut settings = self.solver.settings().clone();
            settings.max_iter = self.config.solver.max_iter;
            let _ = self.solver.set_settings(settings);
        }
        info
    }

    /// The first solve's starting point: the measured state held, σ on the schedule, the
    /// plan's thrust (else the hover thrust).
    fn cold_guess(&mut self, measured: &[f64; NX], targets: &[f64], t: f64) {
        let (n, h) = (self.config.horizon.stages, self.config.horizon.stage_s);
        let layout = self.solver.layout().clone();
        let z = &mut self.solver.iterate_mut().z;
        for k in 0..=n {
            let zk = &mut z[layout.z(k)];
            zk[..NX].copy_from_slice(measured);
            zk[SIGMA] = targets[k];
            if k < n {
                let f = match &self.plan {
                    Some(p) => p.thrust_at_time(t + k as f64 * h),
                    None => self.hover,
                };
                zk[THRUST..THRUST + NU].copy_from_slice(&f);
                zk[THRUST + INPUTS - 1] = ((targets[k + 1] - targets[k]) / h).max(0.0);
            }
        }
    }

    fn fallback(
        &mut self,
        status: StepStatus,
        solver_status: Option<Status>,
        iterations: usize,
        started: Instant,
        measured: &[f64; NX],
    ) -> Command {
        self.consecutive_failures += 1;
        self.since_previous += 1;
        let (thrust, source) = match self.previous.get(self.since_previous) {
            Some(f) => (*f, CommandSource::PreviousPlan(self.since_previous)),
            None => ([0.0; NU], CommandSource::Zero),
        };
        self.command(
            thrust,
            source,
            status,
            solver_status,
            iterations,
            started,
            measured,
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn command(
        &self,
        thrust: [f64; NU],
        source: CommandSource,
        status: StepStatus,
        solver_status: Option<Status>,
        iterations: usize,
        started: Instant,
        measured: &[f64; NX],
    ) -> Command {
        let bound = self.config.inspection.thrust_bound_n;
        let thrust: [f64; NU] = core::array::from_fn(|j| {
            let f = thrust[j];
            if f.is_finite() {
                f.clamp(-bound, bound)
            } else {
                0.0
            }
        });
        let wrench = self.model.thrust_wrench(&thrust);
        let system_power_w: f64 = (0..6).map(|i| wrench[i] * measured[6 + i]).sum();
        let at = self.geometry.at(self.sigma);
        let mut target = [0.0; NX];
        target[..3].copy_from_slice(&at.position);
        target[5] = at.yaw;
        Command {
            thrust,
            target,
            diagnostics: Diagnostics {
                status,
                solver_status,
                iterations,
                solve_time_us: started.elapsed().as_secs_f64() * 1e6,
                predicted_cost: f64::NAN,
                system_power_w: if system_power_w.is_finite() {
                    system_power_w
                } else {
                    f64::NAN
                },
                planned_power_max_w: f64::NAN,
                bounds_relaxed: false,
                thrust_bound: bound,
                consecutive_failures: self.consecutive_failures,
                source,
                power_bound_reached: false,
                max_iter: self.config.solver.max_iter,
                deadline_missed: false,
                failure_action: None,
                current_estimate_mps: self
                    .sea
                    .as_ref()
                    .and_then(|s| s.latest())
                    .map_or([f64::NAN; 3], |e| e.current_world),
            },
        }
    }
}
