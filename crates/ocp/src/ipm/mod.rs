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
//!
//! Equation numbers `W&B (n)` and sections `W&B §n` refer to A. Wächter, L. T. Biegler, "On
//! the implementation of an interior-point filter line-search algorithm for large-scale
//! nonlinear programming", Math. Prog. 106 (2006) 25–57.
//!
//! The files, in the order of an iteration:
//! - `algorithm`: `solve`, the main loop;
//! - `data` and `init`: the problem's bounds, the starting point and its multipliers;
//! - `eval`: the problem functions and their derivatives at the current point;
//! - `residuals`: the optimality error (termination and barrier update);
//! - `termination`: when and how a solve ends;
//! - `newton`, `equality`, `refine`: the Newton system, its equality rows and refinement;
//! - `step`: the other variables' steps, fraction to the boundary, the update;
//! - `merit`, `line_search`, `soc`: θ and φ, the filter line search, second-order corrections;
//! - `restore`: the feasibility restoration phase;
//! - `point`: reading the point after a solve, warm-start shifting;
//! - `print`: the verbose iteration log.

use std::cell::RefCell;

use crate::iterate::Iterate;
use crate::layout::Layout;
use crate::problem::OcpProblem;
use crate::restoration::RestorationScratch;
use crate::riccati::Riccati;
use crate::settings::Settings;
use crate::status::SolveInfo;
use crate::worker::Worker;
use crate::SetupError;

mod algorithm;
mod data;
mod equality;
mod eval;
mod init;
mod line_search;
mod merit;
mod newton;
mod point;
mod print;
mod refine;
mod residuals;
mod restore;
mod soc;
mod step;
mod termination;

use data::ProblemData;
use equality::Equalities;
use eval::Evaluations;
use line_search::LineSearch;
use newton::Newton;
use refine::Refinement;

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

/// The interior-point solver for one problem layout. All memory is allocated in
/// [`Solver::new`], each workspace by its own constructor from the [`Layout`]; `solve`
/// allocates nothing.
#[derive(Clone, Debug)]
pub struct Solver {
    settings: Settings,
    layout: Layout,
    riccati: Riccati,
    /// Bounds, x̂, row kinds and scaling, read at the start of a solve.
    data: ProblemData,
    /// The current point (the result after a solve) and the best one seen.
    cur: Iterate,
    best: Iterate,
    /// Problem functions and derivatives at the current point.
    eval: Evaluations,
    /// The Newton step and the condensed path rows.
    newton: Newton,
    /// Iterative refinement of the Newton step.
    refine: Refinement,
    /// The Schur complement of the equality path constraints.
    eq: Equalities,
    /// The trial point, the filter and the step saved during second-order corrections.
    ls: LineSearch,
    /// Vectors over z and over the path rows that several steps reuse.
    scratch: Scratch,
    /// The feasibility restoration phase.
    restoration: RestorationPhase,
    // Algorithm state.
    obj_scale: f64,
    mu: f64,
    delta_w_last: f64,
    eq_weight: f64,
    last: Option<SolveInfo>,
}

/// Vectors shared by several steps of an iteration.
#[derive(Clone, Debug)]
struct Scratch {
    /// s_f ∇f − z_L + z_U + Gᵀy (+ the dynamics terms in `errors`), over z.
    grad_lagrangian: Vec<f64>,
    /// Over the path rows: G Δz, least-squares multipliers, y·d, the Schur right-hand side.
    rows: Vec<f64>,
    /// The last state of a shifted point, x_N = F_{N−1}(x_{N−1}, u_{N−1}).
    end_state: Vec<f64>,
}

impl Scratch {
    fn new(layout: &Layout) -> Self {
        Scratch {
            grad_lagrangian: vec![0.0; layout.nz_total()],
            rows: vec![0.0; layout.ng_total()],
            end_state: vec![0.0; layout.x(layout.horizon()).len()],
        }
    }
}

/// The feasibility restoration phase: a solver of the same layout (none inside the
/// restoration itself), the scratch of its objective and the reference point z_R.
#[derive(Clone, Debug)]
struct RestorationPhase {
    solver: Option<Box<Solver>>,
    scratch: RefCell<RestorationScratch>,
    reference: Vec<f64>,
}

impl RestorationPhase {
    fn new(layout: &Layout) -> Self {
        let max_ng = layout.dims.iter().map(|d| d.ng).max().unwrap_or(0);
        let max_nz = layout.dims.iter().map(|d| d.nz()).max().unwrap_or(0);
        RestorationPhase {
            solver: None,
            scratch: RefCell::new(RestorationScratch::new(max_ng, max_nz)),
            reference: vec![0.0; layout.nz_total()],
        }
    }
}

/// The settings of the restoration phase's solver: those of the main phase, quiet, full
/// solves, on one thread.
fn restoration_settings(settings: &Settings) -> Settings {
    Settings {
        verbose: false,
        real_time_iteration: false,
        stage_threads: 1,
        ..settings.clone()
    }
}

/// Start the helper thread of `stage_threads = 2`.
fn spawn_worker() -> Result<Worker, SetupError> {
    Worker::spawn().map_err(|e| SetupError::Thread(e.to_string()))
}

impl Solver {
    /// Size a solver for `problem`'s dimensions with validated `settings`.
    pub fn new<P: OcpProblem + ?Sized>(
        problem: &P,
        settings: Settings,
    ) -> Result<Self, SetupError> {
        let rest_settings = restoration_settings(&settings);
        let mut solver = Self::new_inner(problem, settings)?;
        solver.restoration.solver = Some(Box::new(Self::new_inner(problem, rest_settings)?));
        Ok(solver)
    }

    fn new_inner<P: OcpProblem + ?Sized>(
        problem: &P,
        settings: Settings,
    ) -> Result<Self, SetupError> {
        settings.validate().map_err(SetupError::Settings)?;
        let layout = Layout::of(problem)?;
        let riccati = Riccati::new(&layout);
        Ok(Solver {
            data: ProblemData::new(&layout),
            cur: Iterate::new(&layout),
            best: Iterate::new(&layout),
            eval: Evaluations::new(&layout, &riccati, &settings)?,
            newton: Newton::new(&layout),
            refine: Refinement::new(&layout),
            eq: Equalities::new(&layout),
            ls: LineSearch::new(&layout, settings.max_iter),
            scratch: Scratch::new(&layout),
            restoration: RestorationPhase::new(&layout),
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
        self.ls.filter.reserve_for(settings.max_iter);
        if let Some(rest) = self.restoration.solver.as_mut() {
            rest.set_settings(restoration_settings(&settings))?;
        }
        match (settings.stage_threads, self.eval.worker.0.is_some()) {
            (2, false) => self.eval.worker.0 = Some(spawn_worker()?),
            (1, true) => self.eval.worker.0 = None,
            _ => {}
        }
        self.settings = settings;
        Ok(())
    }
}
