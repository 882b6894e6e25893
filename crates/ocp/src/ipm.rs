//! The primal–dual interior-point method (IPOPT's algorithm, Wächter & Biegler 2006,
//! specialised to multi-stage problems).
//!
//! Each iteration linearises the perturbed KKT conditions of the barrier problem, condenses
//! every inequality into its stage's Hessian and gradient, and solves the remaining
//! stage-structured system by a Riccati recursion ([`Riccati`]). A filter line search with a
//! fraction-to-the-boundary rule globalises it; inertia is corrected by regularising the
//! Hessian until every stage's reduced Hessian is positive definite. Inequality path
//! constraints get slacks (g − s = 0, g_lo ≤ s ≤ g_hi) and are condensed into the stage
//! Hessians. Equality path constraints g = c stay exact: their multipliers come from a small
//! Schur complement G K⁻¹ Gᵀ built from one extra vector sweep of the same factorisation per
//! equality row. A problem whose constraint violation stops decreasing while the equality
//! multipliers diverge is reported locally infeasible, with the least-violating point found.

use std::cell::RefCell;
use std::time::Instant;

use crate::dense::{axpy, gemv_n, gemv_t, norm_inf};
use crate::iterate::Iterate;
use crate::layout::Layout;
use crate::problem::{EvalError, OcpProblem};
use crate::restoration::{Restoration, RestorationScratch};
use crate::riccati::{BlockOffsets, Riccati};
use crate::settings::{HessianMode, Settings};
use crate::status::{Residuals, SolveInfo, Status, Timing};
use crate::worker::{Helper, Worker};
use crate::SetupError;

/// How to initialise a solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Start {
    /// Primal point from the guess buffer, fresh duals, barrier `mu_init`.
    Cold,
    /// Primal point from the guess buffer, fresh duals, barrier `mu_warm`.
    WarmPrimal,
    /// Primal and dual point from the buffer (e.g. the last solution, shifted).
    WarmPrimalDual,
}

// Constants of IPOPT's algorithm (names as in its documentation).
const KAPPA_EPS: f64 = 10.0;
const KAPPA_MU: f64 = 0.2;
const THETA_MU: f64 = 1.5;
const TAU_MIN: f64 = 0.99;
const KAPPA_SIGMA: f64 = 1e10;
const S_MAX: f64 = 100.0;
const GAMMA_THETA: f64 = 1e-5;
const GAMMA_PHI: f64 = 1e-8;
const DELTA_SWITCH: f64 = 1.0;
const S_THETA: f64 = 1.1;
const S_PHI: f64 = 2.3;
const ETA_PHI: f64 = 1e-8;
const GAMMA_ALPHA: f64 = 0.05;
const MAX_LS_TRIALS: usize = 40;
const DELTA_W_INIT: f64 = 1e-4;
const DELTA_W_MIN: f64 = 1e-20;
const DELTA_W_MAX: f64 = 1e40;
const KAPPA_W_MINUS: f64 = 1.0 / 3.0;
const KAPPA_W_PLUS: f64 = 8.0;
const KAPPA_W_PLUS_FIRST: f64 = 100.0;
const CONSTR_MULT_INIT_MAX: f64 = 1e3;
const BOUND_FRAC: f64 = 1e-2;
const PATH_SCALE_MAX_GRADIENT: f64 = 100.0;
const INFEASIBLE_STALL_ITERS: usize = 15;
const INFEASIBLE_MULTIPLIER: f64 = 1e8;
const MAX_RESTORATIONS: usize = 3;
const MAX_SOC: usize = 4;
const EQ_WEIGHT_FACTOR: f64 = 1e2;
const EQ_WEIGHT_RAISE: f64 = 100.0;
const MAX_EQ_WEIGHT_RAISES: usize = 3;
const MAX_REFINEMENT: usize = 4;
const REFINEMENT_TOL: f64 = 1e-14;
const KAPPA_SOC: f64 = 0.99;

/// How a restoration phase ended.
enum RestorationOutcome {
    /// It reached a point that satisfies the equalities: the main phase continues there.
    Feasible,
    /// It converged to a point of positive, locally minimal violation (left as the current point).
    Infeasible,
    /// It did not converge.
    Failed,
}

/// A Newton step: Δz, the new dynamics multipliers π⁺ and the steps of slacks and duals.
#[derive(Clone, Debug)]
struct Step {
    dz: Vec<f64>,
    pi: Vec<f64>,
    ds: Vec<f64>,
    dy: Vec<f64>,
    dzl: Vec<f64>,
    dzu: Vec<f64>,
    dvl: Vec<f64>,
    dvu: Vec<f64>,
}

impl Step {
    fn new(nz: usize, nx: usize, ng: usize) -> Self {
        Step {
            dz: vec![0.0; nz],
            pi: vec![0.0; nx],
            ds: vec![0.0; ng],
            dy: vec![0.0; ng],
            dzl: vec![0.0; nz],
            dzu: vec![0.0; nz],
            dvl: vec![0.0; ng],
            dvu: vec![0.0; ng],
        }
    }

    fn copy_from(&mut self, o: &Step) {
        self.dz.copy_from_slice(&o.dz);
        self.pi.copy_from_slice(&o.pi);
        self.ds.copy_from_slice(&o.ds);
        self.dy.copy_from_slice(&o.dy);
        self.dzl.copy_from_slice(&o.dzl);
        self.dzu.copy_from_slice(&o.dzu);
        self.dvl.copy_from_slice(&o.dvl);
        self.dvu.copy_from_slice(&o.dvu);
    }
}

/// Result of an accepted line search.
#[derive(Clone, Copy, Debug)]
struct Accepted {
    alpha: f64,
    alpha_du: f64,
    merit: Merit,
    /// Whether the filter is augmented (an h-type step).
    augment: bool,
    /// Whether a second-order correction was taken.
    soc: bool,
}

/// Primal quantities at a point: objective, barrier objective φ and constraint violation θ.
#[derive(Clone, Copy, Debug, Default)]
struct Merit {
    objective: f64,
    phi: f64,
    theta: f64,
}

/// The interior-point solver for one problem layout. All memory is allocated in
/// [`Solver::new`]; `solve` allocates nothing.
#[derive(Clone, Debug)]
pub struct Solver {
    settings: Settings,
    layout: Layout,
    riccati: Riccati,
    // Problem data read at the start of a solve.
    x_hat: Vec<f64>,
    zlo: Vec<f64>,
    zhi: Vec<f64>,
    glo: Vec<f64>,
    ghi: Vec<f64>,
    row_eq: Vec<bool>,
    gscale: Vec<f64>,
    // Points.
    cur: Iterate,
    trial: Iterate,
    best: Iterate,
    // Evaluations at the current point (path quantities scaled by `gscale`).
    cost_k: Vec<f64>,
    grad: Vec<f64>,
    fval: Vec<f64>,
    gval: Vec<f64>,
    gjac: Vec<f64>,
    lhess: Vec<f64>,
    /// Σ π ∇²F_k per stage (the layout of `lhess`), evaluated with the Jacobians when the
    /// multipliers of the point were already known (after a step), so that the dynamics'
    /// second derivatives share the first derivatives' forward pass.
    dyn_hess: Vec<f64>,
    /// `dyn_hess` belongs to the current point and multipliers.
    dyn_hess_valid: bool,
    /// The helper thread of `stage_threads = 2`.
    worker: Helper,
    hess_scratch: Vec<f64>,
    // Evaluations at a trial point.
    t_fval: Vec<f64>,
    t_gval: Vec<f64>,
    // The Newton step, a copy of it (while a second-order correction is tried), and the
    // condensed path rows: weight σ, vector w (y⁺ = σ G Δz + w) and residual (g − s or g − c).
    step: Step,
    step_backup: Step,
    // Iterative refinement: residuals of the Newton system and the correction.
    ref_stat: Vec<f64>,
    ref_dyn: Vec<f64>,
    ref_eq: Vec<f64>,
    ref_d0: Vec<f64>,
    corr: Step,
    corr_eq_y: Vec<f64>,
    row_sigma: Vec<f64>,
    row_w: Vec<f64>,
    path_resid: Vec<f64>,
    // Scratch over z (gradient of the Lagrangian) and over g.
    scratch_z: Vec<f64>,
    scratch_g: Vec<f64>,
    filter: Vec<(f64, f64)>,
    // Equality path constraints: rows, their stages, responses K⁻¹Gᵢᵀ and the Schur system.
    eq_rows: Vec<usize>,
    eq_stage: Vec<usize>,
    resp_z: Vec<f64>,
    resp_pi: Vec<f64>,
    schur: Vec<f64>,
    eq_y: Vec<f64>,
    unit_grad: Vec<f64>,
    // Feasibility restoration: a solver of the same layout (none inside the restoration).
    restoration: Option<Box<Solver>>,
    rest_scratch: RefCell<RestorationScratch>,
    rest_ref: Vec<f64>,
    // Algorithm state.
    obj_scale: f64,
    mu: f64,
    delta_w_last: f64,
    eq_weight: f64,
    last: Option<SolveInfo>,
}

/// Optimality measures of the current point.
#[derive(Clone, Copy, Debug, Default)]
struct Errors {
    /// Scaled dual infeasibility ‖∇L‖∞ / s_d.
    dual: f64,
    /// ‖c‖∞ of the equalities (dynamics, slacks, equality path constraints).
    primal: f64,
    /// ‖comp − μ‖∞ / s_c.
    compl_mu: f64,
    /// ‖comp‖∞ / s_c.
    compl: f64,
    /// Unscaled: violation of the original constraints (includes |g − c| of equalities).
    primal_orig: f64,
    /// Unscaled dual infeasibility.
    dual_unscaled: f64,
    /// Unscaled complementarity.
    compl_unscaled: f64,
    /// Largest |y| over the equality path constraints (scaled units).
    eq_multiplier: f64,
}

impl Errors {
    fn e_mu(&self) -> f64 {
        self.dual.max(self.primal).max(self.compl_mu)
    }
    fn e0(&self) -> f64 {
        self.dual.max(self.primal).max(self.compl)
    }
}

impl Solver {
    /// Size a solver for `problem`'s dimensions with validated `settings`.
    pub fn new<P: OcpProblem + ?Sized>(
        problem: &P,
        settings: Settings,
    ) -> Result<Self, SetupError> {
        let mut solver = Self::new_inner(problem, settings.clone())?;
        let rest_settings = Settings {
            verbose: false,
            real_time_iteration: false,
            stage_threads: 1,
            ..settings
        };
        solver.restoration = Some(Box::new(Self::new_inner(problem, rest_settings)?));
        Ok(solver)
    }

    fn new_inner<P: OcpProblem + ?Sized>(
        problem: &P,
        settings: Settings,
    ) -> Result<Self, SetupError> {
        settings.validate().map_err(SetupError::Settings)?;
        let layout = Layout::of(problem)?;
        let riccati = Riccati::new(&layout);
        let (nz, nx, ng) = (layout.nz_total(), layout.nx_total(), layout.ng_total());
        let max_nz = layout.dims.iter().map(|d| d.nz()).max().unwrap_or(0);
        let n_hess = riccati.hess.len();
        let n_gjac = *riccati.off.gjac.last().unwrap_or(&0);
        let cap = settings.max_iter + 4;
        Ok(Solver {
            x_hat: vec![0.0; layout.dims[0].nx],
            zlo: vec![0.0; nz],
            zhi: vec![0.0; nz],
            glo: vec![0.0; ng],
            ghi: vec![0.0; ng],
            row_eq: vec![false; ng],
            gscale: vec![1.0; ng],
            cur: Iterate::new(&layout),
            trial: Iterate::new(&layout),
            best: Iterate::new(&layout),
            cost_k: vec![0.0; layout.horizon() + 1],
            grad: vec![0.0; nz],
            fval: vec![0.0; nx],
            gval: vec![0.0; ng],
            gjac: vec![0.0; n_gjac],
            lhess: vec![0.0; n_hess],
            dyn_hess: vec![0.0; n_hess],
            dyn_hess_valid: false,
            worker: Helper(match settings.stage_threads {
                2 => Some(Worker::spawn().map_err(|e| SetupError::Thread(e.to_string()))?),
                _ => None,
            }),
            hess_scratch: vec![0.0; max_nz * max_nz],
            t_fval: vec![0.0; nx],
            t_gval: vec![0.0; ng],
            step: Step::new(nz, nx, ng),
            step_backup: Step::new(nz, nx, ng),
            ref_stat: vec![0.0; nz],
            ref_dyn: vec![0.0; nx],
            ref_eq: vec![0.0; ng],
            ref_d0: vec![0.0; layout.dims[0].nx],
            corr: Step::new(nz, nx, ng),
            corr_eq_y: vec![0.0; ng],
            row_sigma: vec![0.0; ng],
            row_w: vec![0.0; ng],
            path_resid: vec![0.0; ng],
            scratch_z: vec![0.0; nz],
            scratch_g: vec![0.0; ng],
            filter: Vec::with_capacity(cap),
            eq_rows: Vec::with_capacity(ng),
            eq_stage: Vec::with_capacity(ng),
            resp_z: vec![0.0; ng * nz],
            resp_pi: vec![0.0; ng * nx],
            schur: vec![0.0; ng * ng],
            eq_y: vec![0.0; ng],
            unit_grad: vec![0.0; nz],
            restoration: None,
            rest_scratch: RefCell::new(RestorationScratch::new(
                layout.dims.iter().map(|d| d.ng).max().unwrap_or(0),
                max_nz,
            )),
            rest_ref: vec![0.0; nz],
            obj_scale: 1.0,
            mu: settings.mu_init,
            delta_w_last: 0.0,
            eq_weight: 0.0,
            last: None,
            riccati,
            layout,
            settings,
        })
    }

    /// The settings in use.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Replace the settings (validated; the layout stays).
    pub fn set_settings(&mut self, settings: Settings) -> Result<(), SetupError> {
        settings.validate().map_err(SetupError::Settings)?;
        if settings.max_iter + 4 > self.filter.capacity() {
            self.filter
                .reserve(settings.max_iter + 4 - self.filter.len());
        }
        if let Some(rest) = self.restoration.as_mut() {
            rest.set_settings(Settings {
                verbose: false,
                real_time_iteration: false,
                stage_threads: 1,
                ..settings.clone()
            })?;
        }
        match (settings.stage_threads, self.worker.0.is_some()) {
            (2, false) => {
                self.worker.0 =
                    Some(Worker::spawn().map_err(|e| SetupError::Thread(e.to_string()))?)
            }
            (1, true) => self.worker.0 = None,
            _ => {}
        }
        self.settings = settings;
        Ok(())
    }

    /// The stage layout.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The point the next solve starts from (and, after a solve, its result). Cost-related
    /// multipliers are stored scaled by [`Solver::objective_scale`].
    pub fn iterate(&self) -> &Iterate {
        &self.cur
    }

    /// Mutable access to the starting point (set x, u and, for `WarmPrimalDual`, the duals).
    pub fn iterate_mut(&mut self) -> &mut Iterate {
        &mut self.cur
    }

    /// Objective scaling factor of the last solve (multipliers are in these units).
    pub fn objective_scale(&self) -> f64 {
        self.obj_scale
    }

    /// The summary of the last solve, if any.
    pub fn last_info(&self) -> Option<&SolveInfo> {
        self.last.as_ref()
    }

    /// x_k of the current point.
    pub fn state(&self, k: usize) -> &[f64] {
        &self.cur.z[self.layout.zx(k)]
    }

    /// u_k of the current point.
    pub fn input(&self, k: usize) -> &[f64] {
        &self.cur.z[self.layout.zu(k)]
    }

    /// Write the multipliers of the last solve in the problem's own (unscaled) units and
    /// sign convention of [`crate::kkt`]: `pi` (flat over states), `bound` (= z_U − z_L,
    /// flat over z) and `path` (per row: positive when the upper side is active).
    pub fn unscaled_multipliers(&self, pi: &mut [f64], bound: &mut [f64], path: &mut [f64]) {
        let inv = 1.0 / self.obj_scale;
        for (o, v) in pi.iter_mut().zip(&self.cur.pi) {
            *o = v * inv;
        }
        for ((o, l), u) in bound.iter_mut().zip(&self.cur.zl).zip(&self.cur.zu) {
            *o = (u - l) * inv;
        }
        for ((o, y), d) in path.iter_mut().zip(&self.cur.y).zip(&self.gscale) {
            *o = y * d * inv;
        }
    }

    /// Shift the point one stage towards the start, for warm-starting the next MPC step
    /// (Algorithm 6): stage k takes stage k+1's values (states, inputs, path rows and all their
    /// multipliers, component by component where the dimensions overlap); the last stage keeps
    /// its own, so it is repeated.
    pub fn shift_stages(&mut self) {
        let lay = &self.layout;
        let it = &mut self.cur;
        for k in 0..lay.horizon() {
            let (a, b) = (lay.dims[k], lay.dims[k + 1]);
            let (za, zb) = (lay.z_off[k], lay.z_off[k + 1]);
            let nxm = a.nx.min(b.nx);
            let num = a.nu.min(b.nu);
            for v in [&mut it.z, &mut it.zl, &mut it.zu] {
                v.copy_within(zb..zb + nxm, za);
                v.copy_within(zb + b.nx..zb + b.nx + num, za + a.nx);
            }
            let (xa, xb) = (lay.x_off[k], lay.x_off[k + 1]);
            it.pi.copy_within(xb..xb + nxm, xa);
            let ngm = a.ng.min(b.ng);
            let (ga, gb) = (lay.g_off[k], lay.g_off[k + 1]);
            for v in [&mut it.s, &mut it.y, &mut it.vl, &mut it.vu] {
                v.copy_within(gb..gb + ngm, ga);
            }
        }
    }

    /// The current point as an independent [`KktPoint`](crate::KktPoint) in the problem's
    /// units (allocates; for checking, not for the control loop).
    pub fn kkt_point(&self) -> crate::KktPoint {
        let lay = &self.layout;
        let mut pi = vec![0.0; lay.nx_total()];
        let mut bound = vec![0.0; lay.nz_total()];
        let mut path = vec![0.0; lay.ng_total()];
        self.unscaled_multipliers(&mut pi, &mut bound, &mut path);
        let n = lay.horizon();
        crate::KktPoint {
            x: (0..=n).map(|k| self.cur.z[lay.zx(k)].to_vec()).collect(),
            u: (0..=n).map(|k| self.cur.z[lay.zu(k)].to_vec()).collect(),
            pi: (0..=n).map(|k| pi[lay.x(k)].to_vec()).collect(),
            bound: (0..=n).map(|k| bound[lay.z(k)].to_vec()).collect(),
            path: (0..=n).map(|k| path[lay.g(k)].to_vec()).collect(),
        }
    }

    /// Solve the problem from the point in the buffer. Returns the summary; the primal–dual
    /// point is left in [`Solver::iterate`].
    pub fn solve<P: OcpProblem + ?Sized>(&mut self, problem: &P, start: Start) -> SolveInfo {
        let t_start = Instant::now();
        let mut timing = Timing::default();
        let info = self.solve_inner(problem, start, &mut timing, t_start);
        let mut info = info;
        info.timing = timing;
        info.timing.total = t_start.elapsed().as_secs_f64();
        self.last = Some(info);
        info
    }

    fn fail_info(&self, status: Status, iterations: usize) -> SolveInfo {
        SolveInfo {
            status,
            objective: f64::NAN,
            iterations,
            residuals: Residuals {
                primal: f64::NAN,
                dual: f64::NAN,
                complementarity: f64::NAN,
                scaled_error: f64::NAN,
            },
            mu: self.mu,
            best_iterate: false,
            regularizations: 0,
            timing: Timing::default(),
        }
    }

    fn solve_inner<P: OcpProblem + ?Sized>(
        &mut self,
        problem: &P,
        start: Start,
        timing: &mut Timing,
        t_start: Instant,
    ) -> SolveInfo {
        if self.read_problem(problem).is_err() {
            return self.fail_info(Status::InvalidProblem, 0);
        }
        if self.cur.z.iter().any(|v| !v.is_finite()) {
            return self.fail_info(Status::InvalidProblem, 0);
        }
        self.mu = match start {
            Start::Cold => self.settings.mu_init,
            _ => self.settings.mu_warm,
        };
        self.push_primal_into_bounds(start);

        // First evaluation: derivatives, scaling, then slacks and duals.
        let t = Instant::now();
        if self
            .eval_derivatives(problem, true, start == Start::WarmPrimalDual)
            .is_err()
        {
            timing.derivatives += t.elapsed().as_secs_f64();
            return self.fail_info(Status::EvaluationError, 0);
        }
        timing.derivatives += t.elapsed().as_secs_f64();
        self.init_slacks_and_duals(start);
        if start != Start::WarmPrimalDual {
            let t = Instant::now();
            self.least_squares_multipliers();
            timing.factorization += t.elapsed().as_secs_f64();
        }
        // The path Hessian uses y: re-evaluate the Lagrangian Hessian with the initial duals.
        let t = Instant::now();
        if self.eval_hessian(problem).is_err() {
            return self.fail_info(Status::EvaluationError, 0);
        }
        timing.derivatives += t.elapsed().as_secs_f64();

        self.eq_weight = self.initial_equality_weight();
        self.delta_w_last = 0.0;
        let merit0 = self.merit_of_current(problem);
        let theta_init = merit0.theta;
        let theta_max = 1e4 * theta_init.max(1.0);
        let theta_min = 1e-4 * theta_init.max(1.0);
        self.filter.clear();

        let mut best_e0 = f64::INFINITY;
        let mut best_is_cur;
        let mut regularizations = 0usize;
        let mut ls_failures = 0usize;
        let mut restorations = 0usize;
        let mut best_violation = f64::INFINITY;
        let mut stalled = 0usize;
        let mut iterations = 0usize;
        let mut merit = merit0;

        loop {
            let mut errs = self.errors();
            // Barrier update (monotone Fiacco–McCormick, IPOPT's rule).
            if !self.settings.real_time_iteration {
                let mut changed = false;
                // The barrier's floor: tol/10 (IPOPT), lower if the unscaled complementarity
                // test needs it (a strongly scaled-down objective).
                let mu_floor = (self
                    .settings
                    .tol
                    .min(self.settings.compl_inf_tol * self.obj_scale)
                    / 10.0)
                    .max(self.settings.mu_min);
                while errs.e_mu() <= KAPPA_EPS * self.mu && self.mu > mu_floor {
                    let mu_new = mu_floor.max((KAPPA_MU * self.mu).min(self.mu.powf(THETA_MU)));
                    self.mu = mu_new.max(self.settings.mu_min);
                    changed = true;
                    errs = self.errors();
                    if self.mu <= self.settings.mu_min {
                        break;
                    }
                }
                if changed {
                    self.filter.clear();
                    merit = self.merit_of_current(problem);
                }
            }
            let e0 = errs.e0();
            if e0 < best_e0 {
                best_e0 = e0;
                self.best.copy_from(&self.cur);
                best_is_cur = true;
            } else {
                best_is_cur = false;
            }
            if e0 <= self.settings.tol
                && errs.dual_unscaled <= self.settings.dual_inf_tol
                && errs.compl_unscaled <= self.settings.compl_inf_tol
                && errs.primal_orig <= self.settings.constr_viol_tol
            {
                return self.finish(
                    problem,
                    Status::Solved,
                    iterations,
                    errs,
                    false,
                    regularizations,
                );
            }
            // Local infeasibility: the violation has stopped decreasing over many iterations
            // while the equality multipliers diverge (the proximal steps keep pushing).
            if errs.primal_orig < best_violation * (1.0 - 1e-3) {
                best_violation = errs.primal_orig;
                stalled = 0;
            } else {
                stalled += 1;
            }
            if stalled >= INFEASIBLE_STALL_ITERS
                && errs.primal_orig > self.settings.constr_viol_tol
                && errs.eq_multiplier > INFEASIBLE_MULTIPLIER
            {
                return self.finish(
                    problem,
                    Status::LocallyInfeasible,
                    iterations,
                    errs,
                    false,
                    regularizations,
                );
            }
            if iterations >= self.settings.max_iter {
                return self.finish_on_limit(
                    problem,
                    Status::MaxIterations,
                    iterations,
                    best_is_cur,
                    regularizations,
                );
            }
            if t_start.elapsed().as_secs_f64() >= self.settings.max_time {
                return self.finish_on_limit(
                    problem,
                    Status::MaxTime,
                    iterations,
                    best_is_cur,
                    regularizations,
                );
            }
            iterations += 1;

            // Newton step with inertia correction.
            let t = Instant::now();
            self.assemble_newton();
            let mut factored = self.riccati.factor(&self.layout, 0.0).is_ok();
            // With equality rows, a larger weight ρ on them first (Finsler: the Hessian is
            // positive definite on their null space iff it is for ρ large enough).
            let mut raises = 0;
            while !factored && !self.eq_rows.is_empty() && raises < MAX_EQ_WEIGHT_RAISES {
                raises += 1;
                self.add_equality_weight(self.eq_weight * (EQ_WEIGHT_RAISE - 1.0));
                factored = self.riccati.factor(&self.layout, 0.0).is_ok();
            }
            if !factored {
                let mut delta = if self.delta_w_last == 0.0 {
                    DELTA_W_INIT
                } else {
                    (KAPPA_W_MINUS * self.delta_w_last).max(DELTA_W_MIN)
                };
                loop {
                    regularizations += 1;
                    if self.riccati.factor(&self.layout, delta).is_ok() {
                        factored = true;
                        break;
                    }
                    delta *= if self.delta_w_last == 0.0 {
                        KAPPA_W_PLUS_FIRST
                    } else {
                        KAPPA_W_PLUS
                    };
                    if delta > DELTA_W_MAX {
                        break;
                    }
                }
                self.delta_w_last = delta;
            }
            if !factored {
                timing.factorization += t.elapsed().as_secs_f64();
                return self.finish_on_limit(
                    problem,
                    Status::NumericalError,
                    iterations,
                    best_is_cur,
                    regularizations,
                );
            }
            self.riccati
                .solve(&self.layout, &mut self.step.dz, &mut self.step.pi);
            if !self.eq_rows.is_empty() {
                self.equality_step();
            }
            self.refine_newton_step();
            timing.factorization += t.elapsed().as_secs_f64();
            self.recover_step();
            let tau = TAU_MIN.max(1.0 - self.mu);
            let (alpha_pr_max, alpha_du) = self.max_steps(tau);

            if self.settings.real_time_iteration {
                // One full step; the residuals reported are those of the point it started from
                // (the next control instant evaluates at the shifted point anyway). The
                // objective is that of the new point.
                self.take_step(alpha_pr_max, alpha_du);
                let t = Instant::now();
                let mut objective = 0.0;
                let lay = &self.layout;
                for k in 0..=lay.horizon() {
                    let (x, u) = (&self.cur.z[lay.zx(k)], &self.cur.z[lay.zu(k)]);
                    match problem.cost(k, x, u, None) {
                        Ok(c) if c.is_finite() => objective += c,
                        _ => return self.fail_info(Status::EvaluationError, iterations),
                    }
                }
                timing.derivatives += t.elapsed().as_secs_f64();
                let mut info = self.finish(
                    problem,
                    Status::RealTimeStep,
                    iterations,
                    errs,
                    false,
                    regularizations,
                );
                info.objective = objective;
                return info;
            }

            // Filter line search (with second-order corrections).
            let t = Instant::now();
            let theta0 = merit.theta;
            let accepted =
                self.line_search(problem, merit, alpha_pr_max, alpha_du, theta_max, theta_min);
            timing.line_search += t.elapsed().as_secs_f64();
            if self.settings.verbose {
                let (a, kind) = match accepted {
                    Some(acc) => (
                        acc.alpha,
                        if acc.soc {
                            "soc"
                        } else if acc.augment {
                            "h"
                        } else {
                            "f"
                        },
                    ),
                    None => (0.0, "fail"),
                };
                eprintln!(
                    "{:4} obj {:+.8e} θ {:.2e} dual {:.2e} prim {:.2e} compl {:.2e} μ {:.1e} δ {:.1e} ‖Δz‖ {:.2e} α {:.2e}/{:.2e} {}",
                    iterations, merit.objective, theta0, errs.dual, errs.primal, errs.compl, self.mu,
                    if regularizations > 0 { self.delta_w_last } else { 0.0 }, norm_inf(&self.step.dz), a, alpha_du, kind
                );
            }
            let phi0 = merit.phi;
            let (alpha_taken, alpha_du, new_merit, augment) = match accepted {
                Some(acc) => {
                    ls_failures = 0;
                    (acc.alpha, acc.alpha_du, acc.merit, acc.augment)
                }
                None if self.restoration.is_some() && restorations < MAX_RESTORATIONS => {
                    restorations += 1;
                    let t = Instant::now();
                    let outcome = self.restore(problem);
                    timing.line_search += t.elapsed().as_secs_f64();
                    match outcome {
                        RestorationOutcome::Feasible => {
                            self.filter.clear();
                            merit = self.merit_of_current(problem);
                            continue;
                        }
                        RestorationOutcome::Infeasible => {
                            let errs = self.errors();
                            return self.finish(
                                problem,
                                Status::LocallyInfeasible,
                                iterations,
                                errs,
                                false,
                                regularizations,
                            );
                        }
                        RestorationOutcome::Failed => {
                            return self.finish_on_limit(
                                problem,
                                Status::NumericalError,
                                iterations,
                                best_is_cur,
                                regularizations,
                            );
                        }
                    }
                }
                None => {
                    // No acceptable step: take a short step anyway and forget the filter
                    // (a bounded number of times), else give up with the best iterate.
                    ls_failures += 1;
                    if ls_failures > 4 {
                        return self.finish_on_limit(
                            problem,
                            Status::NumericalError,
                            iterations,
                            best_is_cur,
                            regularizations,
                        );
                    }
                    self.filter.clear();
                    let a = alpha_pr_max.min(1.0) * 0.5f64.powi(ls_failures as i32);
                    match self.merit_at(problem, a) {
                        Some(m) => (a, alpha_du, m, false),
                        None => {
                            return self.finish_on_limit(
                                problem,
                                Status::NumericalError,
                                iterations,
                                best_is_cur,
                                regularizations,
                            )
                        }
                    }
                }
            };
            if augment {
                self.filter
                    .push(((1.0 - GAMMA_THETA) * theta0, phi0 - GAMMA_PHI * theta0));
            }
            self.take_step(alpha_taken, alpha_du);
            merit = new_merit;
            let t = Instant::now();
            let ok = self.eval_derivatives(problem, false, true).is_ok()
                && self.eval_hessian(problem).is_ok();
            timing.derivatives += t.elapsed().as_secs_f64();
            if !ok {
                return self.finish_on_limit(
                    problem,
                    Status::EvaluationError,
                    iterations,
                    false,
                    regularizations,
                );
            }
            // Keep φ consistent with the evaluations just made.
            merit = Merit {
                phi: self.barrier_objective(merit.objective),
                ..merit
            };
        }
    }

    /// The initial weight ρ of the equality rows in the condensed Hessian, relative to the
    /// Hessian's diagonal and the rows' gradients.
    fn initial_equality_weight(&self) -> f64 {
        if self.eq_rows.is_empty() {
            return 0.0;
        }
        let lay = &self.layout;
        let mut hmax = 1.0f64;
        for k in 0..=lay.horizon() {
            let nz = lay.dims[k].nz();
            let off = self.riccati.off.hess[k];
            for i in 0..nz {
                hmax = hmax.max(self.lhess[off + i * nz + i].abs());
            }
        }
        let mut gmax = 1e-12f64;
        for (i, &gi) in self.eq_rows.iter().enumerate() {
            let k = self.eq_stage[i];
            let (ng, nz) = (lay.dims[k].ng, lay.dims[k].nz());
            let r = gi - lay.g_off[k];
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            for j in 0..nz {
                gmax = gmax.max(gj[j * ng + r].abs());
            }
        }
        EQ_WEIGHT_FACTOR * hmax / (gmax * gmax)
    }

    /// Add dρ GᵀG of the equality rows to the condensed Hessians (and dρ Gᵀc to the gradient).
    fn add_equality_weight(&mut self, d_rho: f64) {
        self.eq_weight += d_rho;
        let lay = &self.layout;
        for (i, &gi) in self.eq_rows.iter().enumerate() {
            let k = self.eq_stage[i];
            let (ng, nz) = (lay.dims[k].ng, lay.dims[k].nz());
            let r = gi - lay.g_off[k];
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            let off = self.riccati.off.hess[k];
            let c = self.path_resid[gi];
            self.row_sigma[gi] = self.eq_weight;
            self.row_w[gi] = self.eq_weight * c;
            for a in 0..nz {
                let ga = gj[a * ng + r];
                if ga == 0.0 {
                    continue;
                }
                self.riccati.grad[lay.z_off[k] + a] += d_rho * ga * c;
                for b in 0..nz {
                    self.riccati.hess[off + b * nz + a] += d_rho * ga * gj[b * ng + r];
                }
            }
        }
    }

    /// Residual of the condensed Newton system at the current step into the `ref_*`
    /// buffers; returns its ∞-norm relative to the right-hand side's.
    fn newton_residual(&mut self) -> f64 {
        let lay = &self.layout;
        self.riccati.residual(
            lay,
            &self.step.dz,
            &self.step.pi,
            &mut self.ref_stat,
            &mut self.ref_dyn,
        );
        let nx0 = lay.dims[0].nx;
        self.ref_d0.copy_from_slice(&self.ref_dyn[..nx0]);
        for (i, &gi) in self.eq_rows.iter().enumerate() {
            let k = self.eq_stage[i];
            let (ng, nz) = (lay.dims[k].ng, lay.dims[k].nz());
            let r = gi - lay.g_off[k];
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            let y = self.eq_y[gi];
            let mut gdz = self.path_resid[gi];
            for j in 0..nz {
                let gv = gj[j * ng + r];
                self.ref_stat[lay.z_off[k] + j] += gv * y;
                gdz += gv * self.step.dz[lay.z_off[k] + j];
            }
            self.ref_eq[gi] = gdz;
        }
        let scale = norm_inf(&self.riccati.grad)
            .max(norm_inf(&self.riccati.resid))
            .max(norm_inf(&self.riccati.d0))
            .max(
                self.eq_rows
                    .iter()
                    .fold(0.0f64, |m, &gi| m.max(self.path_resid[gi].abs())),
            )
            .max(1e-300);
        let r = norm_inf(&self.ref_stat)
            .max(norm_inf(&self.ref_dyn[nx0..]))
            .max(norm_inf(&self.ref_d0))
            .max(
                self.eq_rows
                    .iter()
                    .fold(0.0f64, |m, &gi| m.max(self.ref_eq[gi].abs())),
            );
        r / scale
    }

    /// Iterative refinement of the Newton step (as IPOPT does): solve again with the same
    /// factorisation for the residual and add the correction, while that helps.
    fn refine_newton_step(&mut self) {
        let mut res = self.newton_residual();
        for _ in 0..MAX_REFINEMENT {
            if res <= REFINEMENT_TOL {
                return;
            }
            self.swap_refinement_buffers();
            self.riccati
                .resolve(&self.layout, &mut self.step.dz, &mut self.step.pi);
            if !self.eq_rows.is_empty() {
                self.equality_step();
            }
            self.swap_refinement_buffers();
            self.add_correction(1.0);
            let new_res = self.newton_residual();
            if new_res > res {
                // Round-off level: the correction hurt, undo it.
                self.add_correction(-1.0);
                return;
            }
            if new_res >= 0.5 * res {
                return;
            }
            res = new_res;
        }
    }

    /// Exchange the Newton system's right-hand side and solution with the residual and the
    /// correction (so the same solve code computes the correction).
    fn swap_refinement_buffers(&mut self) {
        std::mem::swap(&mut self.riccati.grad, &mut self.ref_stat);
        std::mem::swap(&mut self.riccati.resid, &mut self.ref_dyn);
        std::mem::swap(&mut self.riccati.d0, &mut self.ref_d0);
        std::mem::swap(&mut self.path_resid, &mut self.ref_eq);
        std::mem::swap(&mut self.step, &mut self.corr);
        std::mem::swap(&mut self.eq_y, &mut self.corr_eq_y);
    }

    fn add_correction(&mut self, sign: f64) {
        axpy(sign, &self.corr.dz, &mut self.step.dz);
        axpy(sign, &self.corr.pi, &mut self.step.pi);
        for &gi in &self.eq_rows {
            self.eq_y[gi] += sign * self.corr_eq_y[gi];
        }
    }

    /// The exact multipliers of the equality path constraints for the Newton step just
    /// solved without them, and the step corrected with them:
    /// Δz = Δz₀ + Σ yᵢ Rᵢ with Rᵢ the response to the force Gᵢᵀ, and G Δz = c − g, i.e.
    /// (−G R) y = (g − c) + G Δz₀ (−G R is positive semi-definite; δ_c regularises it).
    fn equality_step(&mut self) {
        let lay = &self.layout;
        let m = self.eq_rows.len();
        let (nzt, nxt) = (lay.nz_total(), lay.nx_total());
        for i in 0..m {
            let (gi, k) = (self.eq_rows[i], self.eq_stage[i]);
            let (ng, nz) = (lay.dims[k].ng, lay.dims[k].nz());
            let r = gi - lay.g_off[k];
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            self.unit_grad.iter_mut().for_each(|v| *v = 0.0);
            for j in 0..nz {
                self.unit_grad[lay.z_off[k] + j] = gj[j * ng + r];
            }
            let (rz, rp) = (
                &mut self.resp_z[i * nzt..(i + 1) * nzt],
                &mut self.resp_pi[i * nxt..(i + 1) * nxt],
            );
            self.riccati.solve_response(lay, &self.unit_grad, k, rz, rp);
        }
        // Row j of G applied to a flat z-vector.
        let g_dot = |solver: &Solver, j: usize, v: &[f64]| -> f64 {
            let (gj_row, k) = (solver.eq_rows[j], solver.eq_stage[j]);
            let lay = &solver.layout;
            let (ng, nz) = (lay.dims[k].ng, lay.dims[k].nz());
            let r = gj_row - lay.g_off[k];
            let gj = &solver.gjac[solver.riccati.off.gjac[k]..solver.riccati.off.gjac[k + 1]];
            (0..nz).map(|c| gj[c * ng + r] * v[lay.z_off[k] + c]).sum()
        };
        for j in 0..m {
            let gi = self.eq_rows[j];
            self.eq_y[j] = self.path_resid[gi] + g_dot(self, j, &self.step.dz);
        }
        // Build −G R (symmetrised: the responses are exact up to round-off), regularise by
        // δ_c relative to its diagonal, more if the linearised equalities are degenerate.
        let mut diag_max = 0.0f64;
        for i in 0..m {
            diag_max = diag_max.max(-g_dot(self, i, &self.resp_z[i * nzt..(i + 1) * nzt]));
        }
        let mut solved = false;
        for rel in [1e-12, 1e-8, 1e-4, 1.0] {
            for i in 0..m {
                for j in 0..=i {
                    let a = -g_dot(self, j, &self.resp_z[i * nzt..(i + 1) * nzt]);
                    let b = -g_dot(self, i, &self.resp_z[j * nzt..(j + 1) * nzt]);
                    self.schur[j * m + i] = 0.5 * (a + b);
                    self.schur[i * m + j] = 0.5 * (a + b);
                }
                self.schur[i * m + i] += rel * diag_max.max(f64::MIN_POSITIVE);
            }
            if crate::dense::potrf(m, &mut self.schur[..m * m]).is_ok() {
                solved = true;
                break;
            }
        }
        let rhs = &mut self.scratch_g[..m];
        rhs.copy_from_slice(&self.eq_y[..m]);
        if solved {
            crate::dense::trsv_lower(m, &self.schur[..m * m], rhs);
            crate::dense::trsv_lower_t(m, &self.schur[..m * m], rhs);
        } else {
            rhs.iter_mut().for_each(|v| *v = 0.0);
        }
        for i in 0..m {
            let y = self.scratch_g[i];
            let gi = self.eq_rows[i];
            self.eq_y[gi] = y;
            axpy(y, &self.resp_z[i * nzt..(i + 1) * nzt], &mut self.step.dz);
            axpy(y, &self.resp_pi[i * nxt..(i + 1) * nxt], &mut self.step.pi);
        }
    }

    /// The filter line search of IPOPT (Wächter & Biegler 2006, Algorithm A) from the current
    /// point along the current step, with up to four second-order corrections when the full
    /// step increases the constraint violation. None if no acceptable step was found.
    fn line_search<P: OcpProblem + ?Sized>(
        &mut self,
        problem: &P,
        merit: Merit,
        alpha_pr_max: f64,
        alpha_du: f64,
        theta_max: f64,
        theta_min: f64,
    ) -> Option<Accepted> {
        let dphi = self.barrier_directional_derivative();
        let (theta0, phi0) = (merit.theta, merit.phi);
        let alpha_min = GAMMA_ALPHA
            * if dphi < 0.0 {
                GAMMA_THETA
                    .min(GAMMA_PHI * theta0 / (-dphi))
                    .min(DELTA_SWITCH * theta0.powf(S_THETA) / (-dphi).powf(S_PHI))
            } else {
                GAMMA_THETA
            };
        // Acceptance of a trial point reached with step `alpha` of the original direction:
        // Some(augment filter?) if acceptable.
        let acceptable = |solver: &Solver, m: &Merit, alpha: f64| -> Option<bool> {
            if m.theta > theta_max || solver.filter_rejects(m.theta, m.phi) {
                return None;
            }
            let switching =
                dphi < 0.0 && alpha * (-dphi).powf(S_PHI) > DELTA_SWITCH * theta0.powf(S_THETA);
            if switching && theta0 <= theta_min {
                (m.phi <= phi0 + ETA_PHI * alpha * dphi).then_some(false)
            } else {
                (m.theta <= (1.0 - GAMMA_THETA) * theta0 || m.phi <= phi0 - GAMMA_PHI * theta0)
                    .then_some(true)
            }
        };
        let mut alpha = alpha_pr_max;
        for trial in 0..MAX_LS_TRIALS {
            if let Some(m) = self.merit_at(problem, alpha) {
                if let Some(augment) = acceptable(self, &m, alpha) {
                    return Some(Accepted {
                        alpha,
                        alpha_du,
                        merit: m,
                        augment,
                        soc: false,
                    });
                }
                if trial == 0 && self.settings.verbose {
                    self.debug_theta_parts("full step");
                }
                if trial == 0 && m.theta >= theta0 {
                    if let Some(acc) =
                        self.second_order_corrections(problem, alpha, m.theta, &acceptable)
                    {
                        return Some(acc);
                    }
                }
            }
            alpha *= 0.5;
            if alpha < alpha_min {
                break;
            }
        }
        None
    }

    /// IPOPT's second-order correction: re-solve the Newton system with the constraint
    /// residual c_soc = α c(x) + c(x + αd) (accumulated over up to four tries), which bends
    /// the step towards the curved constraints. On failure the original step is restored.
    fn second_order_corrections<P: OcpProblem + ?Sized>(
        &mut self,
        problem: &P,
        alpha0: f64,
        theta_trial: f64,
        acceptable: &dyn Fn(&Solver, &Merit, f64) -> Option<bool>,
    ) -> Option<Accepted> {
        self.step_backup.copy_from(&self.step);
        let mut alpha = alpha0;
        // Each correction must shrink the violation of the previous trial point (IPOPT).
        let mut theta_old = theta_trial;
        for _ in 0..MAX_SOC {
            self.accumulate_soc_residuals(alpha);
            self.riccati
                .resolve(&self.layout, &mut self.step.dz, &mut self.step.pi);
            if !self.eq_rows.is_empty() {
                self.equality_step();
            }
            self.refine_newton_step();
            self.recover_step();
            let tau = TAU_MIN.max(1.0 - self.mu);
            let (a_soc, a_du) = self.max_steps(tau);
            let Some(m) = self.merit_at(problem, a_soc) else {
                break;
            };
            if self.settings.verbose {
                eprintln!(
                    "     soc: α {a_soc:.3e} θ {:.3e} (previous trial {theta_old:.3e}) φ {:.6e}",
                    m.theta, m.phi
                );
                self.debug_theta_parts("soc trial");
            }
            if let Some(augment) = acceptable(self, &m, alpha0) {
                return Some(Accepted {
                    alpha: a_soc,
                    alpha_du: a_du,
                    merit: m,
                    augment,
                    soc: true,
                });
            }
            if m.theta > KAPPA_SOC * theta_old {
                break;
            }
            theta_old = m.theta;
            alpha = a_soc;
        }
        self.step.copy_from(&self.step_backup);
        None
    }

    /// c_soc ← α c_soc + c(trial point), for the dynamics, the initial state and the path
    /// rows (starting from the current point's residuals held by the Newton system).
    fn accumulate_soc_residuals(&mut self, alpha: f64) {
        let lay = &self.layout;
        let n = lay.horizon();
        for k in 0..n {
            let rn = lay.x(k + 1);
            let zn = lay.zx(k + 1);
            for ((c, f), x) in self.riccati.resid[rn.clone()]
                .iter_mut()
                .zip(&self.t_fval[rn])
                .zip(&self.trial.z[zn])
            {
                *c = alpha * *c + (f - x);
            }
        }
        for ((d0, xh), x) in self
            .riccati
            .d0
            .iter_mut()
            .zip(&self.x_hat)
            .zip(&self.trial.z[lay.zx(0)])
        {
            *d0 = alpha * *d0 + (xh - x);
        }
        for k in 0..=n {
            let ng = lay.dims[k].ng;
            if ng == 0 {
                continue;
            }
            let nz = lay.dims[k].nz();
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            for (r, gi) in lay.g(k).enumerate() {
                let trial_resid = if self.row_eq[gi] {
                    self.t_gval[gi] - self.glo[gi]
                } else {
                    self.t_gval[gi] - self.trial.s[gi]
                };
                let new = alpha * self.path_resid[gi] + trial_resid;
                let change = new - self.path_resid[gi];
                self.path_resid[gi] = new;
                // w = σ c + w₀, and the gradient carries Gᵀ w.
                let dw = self.row_sigma[gi] * change;
                self.row_w[gi] += dw;
                for j in 0..nz {
                    self.riccati.grad[lay.z_off[k] + j] += gj[j * ng + r] * dw;
                }
            }
        }
    }

    /// Minimise the violation of the equality path constraints from the current point.
    fn restore<P: OcpProblem + ?Sized>(&mut self, problem: &P) -> RestorationOutcome {
        let Some(mut rest) = self.restoration.take() else {
            return RestorationOutcome::Failed;
        };
        self.rest_ref.copy_from_slice(&self.cur.z);
        rest.cur.z.copy_from_slice(&self.cur.z);
        let zeta = self.mu.sqrt().min(1e-2) * 1e-3;
        let info = {
            let wrapper = Restoration {
                inner: problem,
                reference: &self.rest_ref,
                z_off: &self.layout.z_off,
                row_scale: &self.gscale,
                g_off: &self.layout.g_off,
                zeta,
                scratch: &self.rest_scratch,
            };
            // Through `dyn`: the restoration of a restoration problem is the same instance.
            rest.solve(&wrapper as &dyn OcpProblem, Start::WarmPrimal)
        };
        self.cur.z.copy_from_slice(&rest.cur.z);
        self.restoration = Some(rest);
        if self.verbose_enabled() {
            eprintln!(
                "     restoration: {} after {} iterations, violation objective {:.3e}",
                info.status, info.iterations, info.objective
            );
        }
        if self.eval_derivatives(problem, false, false).is_err() {
            return RestorationOutcome::Failed;
        }
        let errs = self.errors();
        if errs.primal_orig <= self.settings.constr_viol_tol {
            self.init_slacks_and_duals(Start::WarmPrimal);
            self.least_squares_multipliers();
            if self.eval_hessian(problem).is_err() {
                return RestorationOutcome::Failed;
            }
            return RestorationOutcome::Feasible;
        }
        if info.status.is_success() {
            RestorationOutcome::Infeasible
        } else {
            RestorationOutcome::Failed
        }
    }

    fn verbose_enabled(&self) -> bool {
        self.settings.verbose
    }

    fn finish_on_limit<P: OcpProblem + ?Sized>(
        &mut self,
        problem: &P,
        status: Status,
        iterations: usize,
        best_is_cur: bool,
        regularizations: usize,
    ) -> SolveInfo {
        let mut from_best = false;
        if !best_is_cur {
            self.cur.copy_from(&self.best);
            from_best = true;
            if self.eval_derivatives(problem, false, false).is_err() {
                return self.fail_info(Status::EvaluationError, iterations);
            }
        }
        let errs = self.errors();
        let status = if errs.e0() <= self.settings.acceptable_tol
            && errs.primal_orig
                <= self
                    .settings
                    .constr_viol_tol
                    .max(self.settings.acceptable_tol)
        {
            Status::AcceptableSolved
        } else {
            status
        };
        self.finish(
            problem,
            status,
            iterations,
            errs,
            from_best,
            regularizations,
        )
    }

    fn finish<P: OcpProblem + ?Sized>(
        &mut self,
        _problem: &P,
        status: Status,
        iterations: usize,
        errs: Errors,
        best_iterate: bool,
        regularizations: usize,
    ) -> SolveInfo {
        SolveInfo {
            status,
            objective: self.cost_k.iter().sum(),
            iterations,
            residuals: Residuals {
                primal: errs.primal_orig,
                dual: errs.dual_unscaled,
                complementarity: errs.compl_unscaled,
                scaled_error: errs.e0(),
            },
            mu: self.mu,
            best_iterate,
            regularizations,
            timing: Timing::default(),
        }
    }

    // ----------------------------------------------------------------------------------
    // Problem data and initial point

    fn read_problem<P: OcpProblem + ?Sized>(&mut self, problem: &P) -> Result<(), ()> {
        let lay = &self.layout;
        if problem.horizon() != lay.horizon() {
            return Err(());
        }
        for k in 0..=lay.horizon() {
            if problem.dims(k) != lay.dims[k] {
                return Err(());
            }
            let r = lay.z(k);
            let (lo, hi) = (&mut self.zlo[r.clone()], &mut self.zhi[r]);
            lo.iter_mut().for_each(|v| *v = f64::NEG_INFINITY);
            hi.iter_mut().for_each(|v| *v = f64::INFINITY);
            problem.bounds(k, lo, hi);
            let rg = lay.g(k);
            let (glo, ghi) = (&mut self.glo[rg.clone()], &mut self.ghi[rg]);
            glo.iter_mut().for_each(|v| *v = f64::NEG_INFINITY);
            ghi.iter_mut().for_each(|v| *v = f64::INFINITY);
            if lay.dims[k].ng > 0 {
                problem.path_bounds(k, glo, ghi);
            }
        }
        problem.initial_state(&mut self.x_hat);
        if self.x_hat.iter().any(|v| !v.is_finite()) {
            return Err(());
        }
        for (l, h) in self.zlo.iter().zip(&self.zhi) {
            if l.is_nan() || h.is_nan() || l >= h || *l == f64::INFINITY || *h == f64::NEG_INFINITY
            {
                return Err(());
            }
        }
        for i in 0..self.glo.len() {
            let (l, h) = (self.glo[i], self.ghi[i]);
            if l.is_nan() || h.is_nan() || l > h || l == f64::INFINITY || h == f64::NEG_INFINITY {
                return Err(());
            }
            self.row_eq[i] = l == h;
        }
        self.eq_rows.clear();
        self.eq_stage.clear();
        for k in 0..=self.layout.horizon() {
            for gi in self.layout.g(k) {
                if self.row_eq[gi] {
                    self.eq_rows.push(gi);
                    self.eq_stage.push(k);
                }
            }
        }
        Ok(())
    }

    /// IPOPT's bound push: move the primal point strictly inside its bounds.
    fn push_primal_into_bounds(&mut self, start: Start) {
        let kappa = self.bound_push(start);
        for i in 0..self.cur.z.len() {
            self.cur.z[i] = project_into(self.cur.z[i], self.zlo[i], self.zhi[i], kappa);
        }
        // x_0 is fixed by x_0 = x̂: start there (if inside its bounds).
        let r = self.layout.zx(0);
        for (i, zi) in r.enumerate() {
            let v = self.x_hat[i];
            if v > self.zlo[zi] && v < self.zhi[zi] {
                self.cur.z[zi] = v;
            }
        }
    }

    fn init_slacks_and_duals(&mut self, start: Start) {
        let kappa = self.bound_push(start);
        let warm_duals = start == Start::WarmPrimalDual;
        if warm_duals {
            self.mu = self.barrier_of_given_point(kappa);
        }
        let mu = self.mu;
        for i in 0..self.gval.len() {
            let g = self.gval[i];
            if self.row_eq[i] {
                if !warm_duals {
                    self.cur.y[i] = 0.0;
                }
            } else {
                let (l, h) = (self.glo[i], self.ghi[i]);
                let s = project_into(g, l, h, kappa);
                self.cur.s[i] = s;
                if warm_duals {
                    let y = self.cur.y[i];
                    self.cur.vl[i] = if l.is_finite() {
                        (-y).max(mu / (s - l))
                    } else {
                        0.0
                    };
                    self.cur.vu[i] = if h.is_finite() {
                        y.max(mu / (h - s))
                    } else {
                        0.0
                    };
                } else if start == Start::Cold {
                    self.cur.vl[i] = if l.is_finite() { 1.0 } else { 0.0 };
                    self.cur.vu[i] = if h.is_finite() { 1.0 } else { 0.0 };
                } else {
                    self.cur.vl[i] = if l.is_finite() { mu / (s - l) } else { 0.0 };
                    self.cur.vu[i] = if h.is_finite() { mu / (h - s) } else { 0.0 };
                }
                self.cur.y[i] = self.cur.vu[i] - self.cur.vl[i];
            }
        }
        for i in 0..self.cur.z.len() {
            let z = self.cur.z[i];
            let (l, h) = (self.zlo[i], self.zhi[i]);
            if warm_duals {
                self.cur.zl[i] = if l.is_finite() {
                    self.cur.zl[i].max(mu / (z - l))
                } else {
                    0.0
                };
                self.cur.zu[i] = if h.is_finite() {
                    self.cur.zu[i].max(mu / (h - z))
                } else {
                    0.0
                };
            } else if start == Start::Cold {
                // IPOPT's bound_mult_init_val.
                self.cur.zl[i] = if l.is_finite() { 1.0 } else { 0.0 };
                self.cur.zu[i] = if h.is_finite() { 1.0 } else { 0.0 };
            } else {
                self.cur.zl[i] = if l.is_finite() { mu / (z - l) } else { 0.0 };
                self.cur.zu[i] = if h.is_finite() { mu / (h - z) } else { 0.0 };
            }
        }
    }

    /// The bound push of a start: IPOPT's for a cold start, a small one for warm starts (the
    /// previous solution's active bounds should stay nearly active).
    fn bound_push(&self, start: Start) -> f64 {
        match start {
            Start::Cold => self.settings.bound_push,
            _ => self.settings.warm_bound_push,
        }
    }

    /// The barrier parameter a warm start begins with: the average complementarity of the
    /// given point (slacks projected as the initialisation will), within [mu_min, mu_warm].
    fn barrier_of_given_point(&self, kappa: f64) -> f64 {
        let mut sum = 0.0;
        let mut cnt = 0usize;
        for i in 0..self.cur.z.len() {
            let z = self.cur.z[i];
            if self.zlo[i].is_finite() {
                sum += (z - self.zlo[i]) * self.cur.zl[i].max(0.0);
                cnt += 1;
            }
            if self.zhi[i].is_finite() {
                sum += (self.zhi[i] - z) * self.cur.zu[i].max(0.0);
                cnt += 1;
            }
        }
        for i in 0..self.gval.len() {
            if self.row_eq[i] {
                continue;
            }
            let (l, h) = (self.glo[i], self.ghi[i]);
            let s = project_into(self.gval[i], l, h, kappa);
            if l.is_finite() {
                sum += (s - l) * self.cur.vl[i].max(0.0);
                cnt += 1;
            }
            if h.is_finite() {
                sum += (h - s) * self.cur.vu[i].max(0.0);
                cnt += 1;
            }
        }
        if cnt == 0 {
            return self.settings.mu_warm;
        }
        (sum / cnt as f64).clamp(self.settings.mu_min, self.settings.mu_warm)
    }

    /// Least-squares estimate of the equality multipliers (IPOPT's initial multipliers):
    /// π and y minimise ‖∇f − z_L + z_U + Jᵀπ + Gᵀy‖² + ‖y − (v_U − v_L)‖² over the
    /// inequality rows (their slack stationarity), with the equality rows exact. It is the
    /// Riccati recursion with identity Hessians plus GᵀG for the inequality rows and no
    /// residuals; estimates above 10³ are dropped as IPOPT does.
    fn least_squares_multipliers(&mut self) {
        self.cur.y.iter_mut().for_each(|v| *v = 0.0);
        self.lagrangian_gradient_without_dynamics();
        self.riccati.grad.copy_from_slice(&self.scratch_z);
        let lay = &self.layout;
        for k in 0..=lay.horizon() {
            let d = lay.dims[k];
            let nz = d.nz();
            let off = self.riccati.off.hess[k];
            let h = &mut self.riccati.hess[off..off + nz * nz];
            h.iter_mut().for_each(|v| *v = 0.0);
            for i in 0..nz {
                h[i * nz + i] = 1.0;
            }
            if d.ng == 0 {
                continue;
            }
            let ng = d.ng;
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            for (r, gi) in lay.g(k).enumerate() {
                if self.row_eq[gi] {
                    self.path_resid[gi] = 0.0;
                    continue;
                }
                let rs = self.cur.vu[gi] - self.cur.vl[gi];
                self.row_w[gi] = rs;
                for a in 0..nz {
                    let ga = gj[a * ng + r];
                    self.riccati.grad[lay.z_off[k] + a] += ga * rs;
                    for b in 0..nz {
                        h[b * nz + a] += ga * gj[b * ng + r];
                    }
                }
            }
        }
        self.riccati.resid.iter_mut().for_each(|v| *v = 0.0);
        self.riccati.d0.iter_mut().for_each(|v| *v = 0.0);
        let mut ok = self.riccati.factor(&self.layout, 0.0).is_ok();
        if ok {
            self.riccati
                .solve(&self.layout, &mut self.step.dz, &mut self.step.pi);
            if !self.eq_rows.is_empty() {
                self.equality_step();
            }
            // y = G d + r_s on the inequality rows.
            let lay = &self.layout;
            for k in 0..=lay.horizon() {
                let (ng, nz) = (lay.dims[k].ng, lay.dims[k].nz());
                let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
                for (r, gi) in lay.g(k).enumerate() {
                    self.scratch_g[gi] = if self.row_eq[gi] {
                        self.eq_y[gi]
                    } else {
                        self.row_w[gi]
                            + (0..nz)
                                .map(|a| gj[a * ng + r] * self.step.dz[lay.z_off[k] + a])
                                .sum::<f64>()
                    };
                }
            }
            ok = norm_inf(&self.step.pi).max(norm_inf(&self.scratch_g)) <= CONSTR_MULT_INIT_MAX
                && self
                    .step
                    .pi
                    .iter()
                    .chain(&self.scratch_g)
                    .all(|v| v.is_finite());
        }
        if ok {
            self.cur.pi.copy_from_slice(&self.step.pi);
            self.cur.y.copy_from_slice(&self.scratch_g);
        } else {
            self.cur.pi.iter_mut().for_each(|v| *v = 0.0);
            for i in 0..self.cur.y.len() {
                self.cur.y[i] = if self.row_eq[i] {
                    0.0
                } else {
                    self.cur.vu[i] - self.cur.vl[i]
                };
            }
        }
    }

    // ----------------------------------------------------------------------------------
    // Evaluations

    /// Values and first derivatives at the current point; on the first call of a solve also
    /// the scaling of the objective and of the path constraints.
    ///
    /// With `with_hessian` (and exact second derivatives) the dynamics' Hessians at the
    /// current multipliers π are evaluated in the same call as their Jacobians and kept for
    /// [`Self::eval_hessian`]; pass it only when π is the point's final π.
    fn eval_derivatives<P: OcpProblem + ?Sized>(
        &mut self,
        problem: &P,
        first: bool,
        with_hessian: bool,
    ) -> Result<(), EvalError> {
        let with_hessian = with_hessian && self.settings.hessian == HessianMode::Exact;
        self.dyn_hess_valid = false;
        let lay = &self.layout;
        let n = lay.horizon();
        for k in 0..=n {
            let (rx, ru, rz) = (lay.zx(k), lay.zu(k), lay.z(k));
            let z = &self.cur.z;
            let c = problem.cost(
                k,
                &z[rx.clone()],
                &z[ru.clone()],
                Some(&mut self.grad[rz.clone()]),
            )?;
            if !c.is_finite() || self.grad[rz.clone()].iter().any(|v| !v.is_finite()) {
                return Err(nonfinite("cost", k));
            }
            self.cost_k[k] = c;
            let ng = lay.dims[k].ng;
            if ng > 0 {
                let rg = lay.g(k);
                let gj = &mut self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
                problem.path(
                    k,
                    &z[rx.clone()],
                    &z[ru.clone()],
                    &mut self.gval[rg.clone()],
                    Some(gj),
                )?;
                if self.gval[rg.clone()].iter().any(|v| !v.is_finite())
                    || gj.iter().any(|v| !v.is_finite())
                {
                    return Err(nonfinite("path constraints", k));
                }
                if first {
                    // Gradient-based scaling of each row (IPOPT's default).
                    let nz = lay.dims[k].nz();
                    for (r, gi) in rg.clone().enumerate() {
                        let mut m = 0.0f64;
                        for j in 0..nz {
                            m = m.max(gj[j * ng + r].abs());
                        }
                        self.gscale[gi] = if m > PATH_SCALE_MAX_GRADIENT {
                            PATH_SCALE_MAX_GRADIENT / m
                        } else {
                            1.0
                        };
                    }
                }
                let nz = lay.dims[k].nz();
                for (r, gi) in rg.enumerate() {
                    let d = self.gscale[gi];
                    self.gval[gi] *= d;
                    for j in 0..nz {
                        gj[j * ng + r] *= d;
                    }
                }
            }
        }
        self.eval_dynamics(problem, with_hessian)?;
        if first {
            let gmax = norm_inf(&self.grad);
            self.obj_scale = if gmax > self.settings.obj_scaling_max_gradient {
                self.settings.obj_scaling_max_gradient / gmax
            } else {
                1.0
            };
            // Scale the bounds of the path constraints with their rows.
            for i in 0..self.glo.len() {
                self.glo[i] *= self.gscale[i];
                self.ghi[i] *= self.gscale[i];
            }
        }
        self.dyn_hess_valid = with_hessian;
        Ok(())
    }

    /// F_k and ∂F_k/∂z_k (and Σ π ∇²F_k into `dyn_hess` with `with_hessian`) of every
    /// interval at the current point: split between this thread and the helper when there is
    /// one and the problem allows it ([`OcpProblem::as_sync`]), the same numbers either way.
    fn eval_dynamics<P: OcpProblem + ?Sized>(
        &mut self,
        problem: &P,
        with_hessian: bool,
    ) -> Result<(), EvalError> {
        let lay = &self.layout;
        let n = lay.horizon();
        let off = &self.riccati.off;
        let (z, pi) = (&self.cur.z, &self.cur.pi);
        let (fval, jac, dh) = (&mut self.fval, &mut self.riccati.jac, &mut self.dyn_hess);
        match (&self.worker.0, problem.as_sync()) {
            (Some(worker), Some(p)) if n >= 2 => {
                let m = n / 2;
                let base = [lay.x_off[m + 1], off.jac[m], off.hess[m]];
                let (f_a, f_b) = fval.split_at_mut(base[0]);
                let (j_a, j_b) = jac.split_at_mut(base[1]);
                let (h_a, h_b) = dh.split_at_mut(base[2]);
                let (a, b) = worker.join(
                    || {
                        let out = StageOutputs {
                            base: [0; 3],
                            fval: f_a,
                            jac: j_a,
                            hess: h_a,
                        };
                        dynamics_range(p, lay, off, z, pi, 0..m, out, with_hessian)
                    },
                    || {
                        let out = StageOutputs {
                            base,
                            fval: f_b,
                            jac: j_b,
                            hess: h_b,
                        };
                        dynamics_range(p, lay, off, z, pi, m..n, out, with_hessian)
                    },
                );
                a.and(b)
            }
            _ => {
                let out = StageOutputs {
                    base: [0; 3],
                    fval,
                    jac,
                    hess: dh,
                };
                dynamics_range(problem, lay, off, z, pi, 0..n, out, with_hessian)
            }
        }
    }

    /// The Hessian of the (scaled) Lagrangian at the current point, per stage.
    fn eval_hessian<P: OcpProblem + ?Sized>(&mut self, problem: &P) -> Result<(), EvalError> {
        let lay = &self.layout;
        let n = lay.horizon();
        for k in 0..=n {
            let nz = lay.dims[k].nz();
            let (rx, ru) = (lay.zx(k), lay.zu(k));
            let z = &self.cur.z;
            let (x, u) = (&z[rx], &z[ru]);
            let off = self.riccati.off.hess[k];
            let hs = &mut self.hess_scratch[..nz * nz];
            hs.iter_mut().for_each(|v| *v = 0.0);
            problem.add_cost_hessian(k, x, u, hs)?;
            let lh = &mut self.lhess[off..off + nz * nz];
            for (o, v) in lh.iter_mut().zip(hs.iter()) {
                *o = self.obj_scale * v;
            }
            if k < n && self.settings.hessian == HessianMode::Exact {
                if self.dyn_hess_valid {
                    for (o, v) in lh.iter_mut().zip(&self.dyn_hess[off..off + nz * nz]) {
                        *o += v;
                    }
                } else {
                    problem.add_dynamics_hessian(k, x, u, &self.cur.pi[lay.x(k + 1)], lh)?;
                }
            }
            let ng = lay.dims[k].ng;
            if ng > 0 {
                let rg = lay.g(k);
                let m = &mut self.scratch_g[rg.clone()];
                for ((mi, yi), di) in m
                    .iter_mut()
                    .zip(&self.cur.y[rg.clone()])
                    .zip(&self.gscale[rg.clone()])
                {
                    *mi = yi * di;
                }
                problem.add_path_hessian(k, x, u, m, lh)?;
            }
            if lh.iter().any(|v| !v.is_finite()) {
                return Err(nonfinite("Hessian", k));
            }
        }
        self.dyn_hess_valid = false;
        Ok(())
    }

    /// s_f ∇f − z_L + z_U + Gᵀy into `scratch_z` (no dynamics terms).
    fn lagrangian_gradient_without_dynamics(&mut self) {
        let lay = &self.layout;
        for i in 0..self.grad.len() {
            self.scratch_z[i] = self.obj_scale * self.grad[i] - self.cur.zl[i] + self.cur.zu[i];
        }
        for k in 0..=lay.horizon() {
            let ng = lay.dims[k].ng;
            if ng == 0 {
                continue;
            }
            let nz = lay.dims[k].nz();
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            let r = lay.z(k);
            gemv_t(
                ng,
                nz,
                gj,
                &self.cur.y[lay.g(k)],
                1.0,
                &mut self.scratch_z[r],
            );
        }
    }

    /// The optimality measures of the current point (IPOPT's scaled E_μ pieces).
    fn errors(&mut self) -> Errors {
        let mu = self.mu;
        // Dual residual over z.
        self.lagrangian_gradient_without_dynamics();
        let lay = &self.layout;
        let n = lay.horizon();
        for k in 0..=n {
            let nx = lay.dims[k].nx;
            let r = lay.z(k);
            let zo = r.start;
            for i in 0..nx {
                self.scratch_z[zo + i] -= self.cur.pi[lay.x_off[k] + i];
            }
            if k < n {
                let nz = lay.dims[k].nz();
                let nxn = lay.dims[k + 1].nx;
                let jac = &self.riccati.jac[self.riccati.off.jac[k]..self.riccati.off.jac[k + 1]];
                gemv_t(
                    nxn,
                    nz,
                    jac,
                    &self.cur.pi[lay.x(k + 1)],
                    1.0,
                    &mut self.scratch_z[r],
                );
            }
        }
        let mut dual = norm_inf(&self.scratch_z);
        let mut primal = 0.0f64;
        let mut primal_orig = 0.0f64;
        let mut compl = 0.0f64;
        let mut compl_mu = 0.0f64;
        let mut eq_multiplier = 0.0f64;
        let mut mult_sum = 0.0;
        let mut mult_cnt = 0usize;
        let mut bound_sum = 0.0;
        let mut bound_cnt = 0usize;
        // Dynamics and initial state.
        for k in 0..n {
            let rn = lay.x(k + 1);
            let zn = lay.zx(k + 1);
            for (a, b) in self.fval[rn].iter().zip(&self.cur.z[zn]) {
                let v = (a - b).abs();
                primal = primal.max(v);
                primal_orig = primal_orig.max(v);
            }
        }
        for (a, b) in self.cur.z[lay.zx(0)].iter().zip(&self.x_hat) {
            let v = (a - b).abs();
            primal = primal.max(v);
            primal_orig = primal_orig.max(v);
        }
        for v in &self.cur.pi {
            mult_sum += v.abs();
            mult_cnt += 1;
        }
        // Path rows.
        for i in 0..self.gval.len() {
            let d = self.gscale[i];
            let y = self.cur.y[i];
            mult_sum += y.abs();
            mult_cnt += 1;
            if self.row_eq[i] {
                let r = (self.gval[i] - self.glo[i]).abs();
                primal = primal.max(r);
                primal_orig = primal_orig.max(r / d);
                eq_multiplier = eq_multiplier.max(y.abs());
            } else {
                let s = self.cur.s[i];
                primal = primal.max((self.gval[i] - s).abs());
                let (l, h) = (self.glo[i], self.ghi[i]);
                let g = self.gval[i];
                let viol = (l - g).max(g - h).max(0.0) / d;
                primal_orig = primal_orig.max(viol);
                dual = dual.max((-y - self.cur.vl[i] + self.cur.vu[i]).abs());
                if l.is_finite() {
                    let c = (s - l) * self.cur.vl[i];
                    compl = compl.max(c);
                    compl_mu = compl_mu.max((c - mu).abs());
                    bound_sum += self.cur.vl[i];
                    bound_cnt += 1;
                }
                if h.is_finite() {
                    let c = (h - s) * self.cur.vu[i];
                    compl = compl.max(c);
                    compl_mu = compl_mu.max((c - mu).abs());
                    bound_sum += self.cur.vu[i];
                    bound_cnt += 1;
                }
            }
        }
        for i in 0..self.cur.z.len() {
            let z = self.cur.z[i];
            if self.zlo[i].is_finite() {
                let c = (z - self.zlo[i]) * self.cur.zl[i];
                compl = compl.max(c);
                compl_mu = compl_mu.max((c - mu).abs());
                bound_sum += self.cur.zl[i];
                bound_cnt += 1;
            }
            if self.zhi[i].is_finite() {
                let c = (self.zhi[i] - z) * self.cur.zu[i];
                compl = compl.max(c);
                compl_mu = compl_mu.max((c - mu).abs());
                bound_sum += self.cur.zu[i];
                bound_cnt += 1;
            }
        }
        let total_cnt = mult_cnt + bound_cnt;
        let s_d = if total_cnt > 0 {
            (S_MAX.max((mult_sum + bound_sum) / total_cnt as f64)) / S_MAX
        } else {
            1.0
        };
        let s_c = if bound_cnt > 0 {
            (S_MAX.max(bound_sum / bound_cnt as f64)) / S_MAX
        } else {
            1.0
        };
        let inv = 1.0 / self.obj_scale;
        Errors {
            dual: dual / s_d,
            primal,
            compl_mu: compl_mu / s_c,
            compl: compl / s_c,
            primal_orig,
            dual_unscaled: dual * inv,
            compl_unscaled: compl * inv,
            eq_multiplier,
        }
    }

    // ----------------------------------------------------------------------------------
    // Newton system

    /// Condense the inequalities into the stage Hessians and gradients (see the module doc).
    fn assemble_newton(&mut self) {
        let mu = self.mu;
        let lay = &self.layout;
        let n = lay.horizon();
        for k in 0..=n {
            let d = lay.dims[k];
            let nz = d.nz();
            let ng = d.ng;
            let off = self.riccati.off.hess[k];
            let rz = lay.z(k);
            // W = ∇²L + Σ_z
            self.riccati.hess[off..off + nz * nz].copy_from_slice(&self.lhess[off..off + nz * nz]);
            for (j, zi) in rz.clone().enumerate() {
                let z = self.cur.z[zi];
                let mut sigma = 0.0;
                let mut gbar = self.obj_scale * self.grad[zi];
                if self.zlo[zi].is_finite() {
                    let dl = z - self.zlo[zi];
                    sigma += self.cur.zl[zi] / dl;
                    gbar -= mu / dl;
                }
                if self.zhi[zi].is_finite() {
                    let du = self.zhi[zi] - z;
                    sigma += self.cur.zu[zi] / du;
                    gbar += mu / du;
                }
                self.riccati.hess[off + j * nz + j] += sigma;
                self.riccati.grad[zi] = gbar;
            }
            if ng == 0 {
                continue;
            }
            // Row weights σ_g and the vector w with y⁺ = σ_g G Δz + w.
            let rg = lay.g(k);
            for gi in rg.clone() {
                let (sigma, w) = if self.row_eq[gi] {
                    // Kept exact by `equality_step`; the weight ρ GᵀG (with ρ Gᵀc in the
                    // gradient) leaves the exact step unchanged but makes the Riccati's
                    // Cholesky test the inertia on the equalities' null space too.
                    let c = self.gval[gi] - self.glo[gi];
                    self.path_resid[gi] = c;
                    (self.eq_weight, self.eq_weight * c)
                } else {
                    let s = self.cur.s[gi];
                    let (l, h) = (self.glo[gi], self.ghi[gi]);
                    let mut sig = 0.0;
                    let mut w0 = 0.0;
                    if l.is_finite() {
                        sig += self.cur.vl[gi] / (s - l);
                        w0 -= mu / (s - l);
                    }
                    if h.is_finite() {
                        sig += self.cur.vu[gi] / (h - s);
                        w0 += mu / (h - s);
                    }
                    self.path_resid[gi] = self.gval[gi] - s;
                    (sig, sig * (self.gval[gi] - s) + w0)
                };
                self.row_sigma[gi] = sigma;
                self.row_w[gi] = w;
            }
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            let hk = &mut self.riccati.hess[off..off + nz * nz];
            // W += Gᵀ diag(σ) G
            for j in 0..nz {
                for i in j..nz {
                    let mut v = 0.0;
                    for (r, gi) in rg.clone().enumerate() {
                        v += gj[i * ng + r] * self.row_sigma[gi] * gj[j * ng + r];
                    }
                    hk[j * nz + i] += v;
                    if i != j {
                        hk[i * nz + j] += v;
                    }
                }
            }
            // g += Gᵀ w
            gemv_t(ng, nz, gj, &self.row_w[rg], 1.0, &mut self.riccati.grad[rz]);
        }
        // Dynamics residuals and the initial-state step.
        for k in 0..n {
            let rn = lay.x(k + 1);
            let zn = lay.zx(k + 1);
            for ((c, f), x) in self.riccati.resid[rn.clone()]
                .iter_mut()
                .zip(&self.fval[rn])
                .zip(&self.cur.z[zn])
            {
                *c = f - x;
            }
        }
        for ((d0, xh), x) in self
            .riccati
            .d0
            .iter_mut()
            .zip(&self.x_hat)
            .zip(&self.cur.z[lay.zx(0)])
        {
            *d0 = xh - x;
        }
    }

    /// Steps of the slacks, elastic variables and bound multipliers from Δz.
    fn recover_step(&mut self) {
        let mu = self.mu;
        let lay = &self.layout;
        for k in 0..=lay.horizon() {
            let ng = lay.dims[k].ng;
            if ng == 0 {
                continue;
            }
            let nz = lay.dims[k].nz();
            let gj = &self.gjac[self.riccati.off.gjac[k]..self.riccati.off.gjac[k + 1]];
            let rg = lay.g(k);
            // scratch_g = G Δz
            gemv_n(
                ng,
                nz,
                gj,
                &self.step.dz[lay.z(k)],
                0.0,
                &mut self.scratch_g[rg.clone()],
            );
            for gi in rg {
                let gdz = self.scratch_g[gi];
                if self.row_eq[gi] {
                    self.step.dy[gi] = self.eq_y[gi] - self.cur.y[gi];
                    self.step.ds[gi] = 0.0;
                    self.step.dvl[gi] = 0.0;
                    self.step.dvu[gi] = 0.0;
                } else {
                    let sigma = self.row_sigma[gi];
                    let w = self.row_w[gi];
                    let s = self.cur.s[gi];
                    let ds = gdz + self.path_resid[gi];
                    self.step.ds[gi] = ds;
                    self.step.dy[gi] = sigma * gdz + w - self.cur.y[gi];
                    let (l, h) = (self.glo[gi], self.ghi[gi]);
                    self.step.dvl[gi] = if l.is_finite() {
                        mu / (s - l) - self.cur.vl[gi] - self.cur.vl[gi] / (s - l) * ds
                    } else {
                        0.0
                    };
                    self.step.dvu[gi] = if h.is_finite() {
                        mu / (h - s) - self.cur.vu[gi] + self.cur.vu[gi] / (h - s) * ds
                    } else {
                        0.0
                    };
                }
            }
        }
        for i in 0..self.cur.z.len() {
            let (z, dz) = (self.cur.z[i], self.step.dz[i]);
            self.step.dzl[i] = if self.zlo[i].is_finite() {
                let dl = z - self.zlo[i];
                mu / dl - self.cur.zl[i] - self.cur.zl[i] / dl * dz
            } else {
                0.0
            };
            self.step.dzu[i] = if self.zhi[i].is_finite() {
                let du = self.zhi[i] - z;
                mu / du - self.cur.zu[i] + self.cur.zu[i] / du * dz
            } else {
                0.0
            };
        }
    }

    /// Fraction-to-the-boundary step limits (primal, dual).
    fn max_steps(&self, tau: f64) -> (f64, f64) {
        let mut ap = 1.0f64;
        let mut ad = 1.0f64;
        let lim = |a: &mut f64, dist: f64, step: f64| {
            if step < 0.0 {
                *a = a.min(-tau * dist / step);
            }
        };
        for i in 0..self.cur.z.len() {
            let (z, dz) = (self.cur.z[i], self.step.dz[i]);
            if self.zlo[i].is_finite() {
                lim(&mut ap, z - self.zlo[i], dz);
                lim(&mut ad, self.cur.zl[i], self.step.dzl[i]);
            }
            if self.zhi[i].is_finite() {
                lim(&mut ap, self.zhi[i] - z, -dz);
                lim(&mut ad, self.cur.zu[i], self.step.dzu[i]);
            }
        }
        for i in 0..self.gval.len() {
            if !self.row_eq[i] {
                let s = self.cur.s[i];
                if self.glo[i].is_finite() {
                    lim(&mut ap, s - self.glo[i], self.step.ds[i]);
                    lim(&mut ad, self.cur.vl[i], self.step.dvl[i]);
                }
                if self.ghi[i].is_finite() {
                    lim(&mut ap, self.ghi[i] - s, -self.step.ds[i]);
                    lim(&mut ad, self.cur.vu[i], self.step.dvu[i]);
                }
            }
        }
        (ap, ad)
    }

    /// Move the current point: primal and equality multipliers by `ap`, bound multipliers by
    /// `ad`, then the κ_Σ safeguard on the bound multipliers.
    fn take_step(&mut self, ap: f64, ad: f64) {
        let mu = self.mu;
        axpy(ap, &self.step.dz, &mut self.cur.z);
        for (p, pn) in self.cur.pi.iter_mut().zip(&self.step.pi) {
            *p += ap * (pn - *p);
        }
        axpy(ap, &self.step.ds, &mut self.cur.s);
        axpy(ap, &self.step.dy, &mut self.cur.y);
        axpy(ad, &self.step.dzl, &mut self.cur.zl);
        axpy(ad, &self.step.dzu, &mut self.cur.zu);
        axpy(ad, &self.step.dvl, &mut self.cur.vl);
        axpy(ad, &self.step.dvu, &mut self.cur.vu);
        let clamp = |v: &mut f64, dist: f64| {
            let lo = mu / (KAPPA_SIGMA * dist);
            let hi = KAPPA_SIGMA * mu / dist;
            *v = v.clamp(lo, hi.max(lo));
        };
        for i in 0..self.cur.z.len() {
            let z = self.cur.z[i];
            if self.zlo[i].is_finite() {
                clamp(&mut self.cur.zl[i], z - self.zlo[i]);
            }
            if self.zhi[i].is_finite() {
                clamp(&mut self.cur.zu[i], self.zhi[i] - z);
            }
        }
        for i in 0..self.gval.len() {
            if !self.row_eq[i] {
                let s = self.cur.s[i];
                if self.glo[i].is_finite() {
                    clamp(&mut self.cur.vl[i], s - self.glo[i]);
                }
                if self.ghi[i].is_finite() {
                    clamp(&mut self.cur.vu[i], self.ghi[i] - s);
                }
            }
        }
    }

    // ----------------------------------------------------------------------------------
    // Line search

    /// ∇φ_μᵀ Δ along the current step.
    fn barrier_directional_derivative(&self) -> f64 {
        let mu = self.mu;
        let mut d = 0.0;
        for i in 0..self.cur.z.len() {
            let (z, dz) = (self.cur.z[i], self.step.dz[i]);
            d += self.obj_scale * self.grad[i] * dz;
            if self.zlo[i].is_finite() {
                d -= mu * dz / (z - self.zlo[i]);
            }
            if self.zhi[i].is_finite() {
                d += mu * dz / (self.zhi[i] - z);
            }
        }
        for i in 0..self.gval.len() {
            if !self.row_eq[i] {
                let s = self.cur.s[i];
                if self.glo[i].is_finite() {
                    d -= mu * self.step.ds[i] / (s - self.glo[i]);
                }
                if self.ghi[i].is_finite() {
                    d += mu * self.step.ds[i] / (self.ghi[i] - s);
                }
            }
        }
        d
    }

    /// φ_μ of the current point given its objective.
    fn barrier_objective(&self, objective: f64) -> f64 {
        barrier_objective_of(self, &self.cur, objective)
    }

    fn merit_of_current<P: OcpProblem + ?Sized>(&mut self, _problem: &P) -> Merit {
        let objective: f64 = self.cost_k.iter().sum();
        let theta = self.theta_of(&self.cur, &self.fval, &self.gval);
        Merit {
            objective,
            phi: self.barrier_objective(objective),
            theta,
        }
    }

    fn theta_of(&self, it: &Iterate, fval: &[f64], gval: &[f64]) -> f64 {
        let lay = &self.layout;
        let n = lay.horizon();
        let mut theta = 0.0;
        for k in 0..n {
            for (a, b) in fval[lay.x(k + 1)].iter().zip(&it.z[lay.zx(k + 1)]) {
                theta += (a - b).abs();
            }
        }
        for (a, b) in it.z[lay.zx(0)].iter().zip(&self.x_hat) {
            theta += (a - b).abs();
        }
        for i in 0..gval.len() {
            theta += if self.row_eq[i] {
                (gval[i] - self.glo[i]).abs()
            } else {
                (gval[i] - it.s[i]).abs()
            };
        }
        theta
    }

    /// Objective, φ and θ at the trial point cur + α Δ (primal part), or None if a function
    /// failed or gave a non-finite value there.
    fn merit_at<P: OcpProblem + ?Sized>(&mut self, problem: &P, alpha: f64) -> Option<Merit> {
        let t = &mut self.trial;
        for (o, (a, b)) in t.z.iter_mut().zip(self.cur.z.iter().zip(&self.step.dz)) {
            *o = a + alpha * b;
        }
        for (o, (a, b)) in t.s.iter_mut().zip(self.cur.s.iter().zip(&self.step.ds)) {
            *o = a + alpha * b;
        }
        let lay = &self.layout;
        let n = lay.horizon();
        let mut objective = 0.0;
        for k in 0..=n {
            let (x, u) = (&t.z[lay.zx(k)], &t.z[lay.zu(k)]);
            let c = problem.cost(k, x, u, None).ok()?;
            if !c.is_finite() {
                return None;
            }
            objective += c;
            if k < n {
                let next = &mut self.t_fval[lay.x(k + 1)];
                problem.dynamics(k, x, u, next, None).ok()?;
                if next.iter().any(|v| !v.is_finite()) {
                    return None;
                }
            }
            if lay.dims[k].ng > 0 {
                let rg = lay.g(k);
                let g = &mut self.t_gval[rg.clone()];
                problem.path(k, x, u, g, None).ok()?;
                for (gv, d) in g.iter_mut().zip(&self.gscale[rg]) {
                    if !gv.is_finite() {
                        return None;
                    }
                    *gv *= d;
                }
            }
        }
        let theta = self.theta_of(&self.trial, &self.t_fval, &self.t_gval);
        let phi = barrier_objective_of(self, &self.trial, objective);
        if !phi.is_finite() {
            return None;
        }
        Some(Merit {
            objective,
            phi,
            theta,
        })
    }

    fn debug_theta_parts(&self, what: &str) {
        let lay = &self.layout;
        let (mut dyn_, mut ineq, mut eq) = (0.0, 0.0, 0.0);
        for k in 0..lay.horizon() {
            for (a, b) in self.t_fval[lay.x(k + 1)]
                .iter()
                .zip(&self.trial.z[lay.zx(k + 1)])
            {
                dyn_ += (a - b).abs();
            }
        }
        for i in 0..self.t_gval.len() {
            if self.row_eq[i] {
                eq += (self.t_gval[i] - self.glo[i]).abs();
            } else {
                ineq += (self.t_gval[i] - self.trial.s[i]).abs();
            }
        }
        eprintln!(
            "     {what}: θ dynamics {dyn_:.3e} inequality rows {ineq:.3e} equality rows {eq:.3e}"
        );
        let _ = what;
    }

    fn filter_rejects(&self, theta: f64, phi: f64) -> bool {
        self.filter.iter().any(|&(ft, fp)| theta >= ft && phi >= fp)
    }
}

/// φ_μ = s_f f − μ Σ ln(distances to the bounds).
fn barrier_objective_of(solver: &Solver, it: &Iterate, objective: f64) -> f64 {
    let mu = solver.mu;
    let phi = solver.obj_scale * objective;
    let mut logs = 0.0;
    for i in 0..it.z.len() {
        let z = it.z[i];
        if solver.zlo[i].is_finite() {
            logs += (z - solver.zlo[i]).ln();
        }
        if solver.zhi[i].is_finite() {
            logs += (solver.zhi[i] - z).ln();
        }
    }
    for i in 0..solver.glo.len() {
        if !solver.row_eq[i] {
            if solver.glo[i].is_finite() {
                logs += (it.s[i] - solver.glo[i]).ln();
            }
            if solver.ghi[i].is_finite() {
                logs += (solver.ghi[i] - it.s[i]).ln();
            }
        }
    }
    phi - mu * logs
}

/// IPOPT's projection of a value strictly inside [l, h] with relative push κ.
fn project_into(v: f64, l: f64, h: f64, kappa: f64) -> f64 {
    if l.is_finite() && h.is_finite() {
        let pl = (kappa * l.abs().max(1.0)).min(BOUND_FRAC * (h - l));
        let pu = (kappa * h.abs().max(1.0)).min(BOUND_FRAC * (h - l));
        v.max(l + pl).min(h - pu)
    } else if l.is_finite() {
        v.max(l + kappa * l.abs().max(1.0))
    } else if h.is_finite() {
        v.min(h - kappa * h.abs().max(1.0))
    } else {
        v
    }
}

fn nonfinite(function: &'static str, stage: usize) -> EvalError {
    EvalError {
        function,
        stage,
        message: "non-finite value".into(),
    }
}

/// Where a range of stages writes: slices of the solver's `fval`, Jacobian and dynamics
/// Hessian buffers that start at the offsets `base` of the whole buffers.
struct StageOutputs<'a> {
    base: [usize; 3],
    fval: &'a mut [f64],
    jac: &'a mut [f64],
    hess: &'a mut [f64],
}

/// The dynamics of the stages `ks` (see [`Solver::eval_dynamics`]).
#[allow(clippy::too_many_arguments)]
fn dynamics_range<P: OcpProblem + ?Sized>(
    problem: &P,
    lay: &Layout,
    off: &BlockOffsets,
    z: &[f64],
    pi: &[f64],
    ks: std::ops::Range<usize>,
    out: StageOutputs<'_>,
    with_hessian: bool,
) -> Result<(), EvalError> {
    let [fb, jb, hb] = out.base;
    for k in ks {
        let (rx, ru) = (lay.zx(k), lay.zu(k));
        let rn = lay.x(k + 1);
        let next = &mut out.fval[rn.start - fb..rn.end - fb];
        let jac = &mut out.jac[off.jac[k] - jb..off.jac[k + 1] - jb];
        if with_hessian {
            let nz = lay.dims[k].nz();
            let h0 = off.hess[k] - hb;
            let dh = &mut out.hess[h0..h0 + nz * nz];
            dh.iter_mut().for_each(|v| *v = 0.0);
            problem.dynamics_with_hessian(k, &z[rx], &z[ru], &pi[rn], next, jac, dh)?;
        } else {
            problem.dynamics(k, &z[rx], &z[ru], next, Some(jac))?;
        }
        if next.iter().any(|v| !v.is_finite()) || jac.iter().any(|v| !v.is_finite()) {
            return Err(nonfinite("dynamics", k));
        }
    }
    Ok(())
}
