//! The whole net-pen inspection as one optimal-control problem (`eompc plan`): minimise the
//! thrusters' electrical energy (Eq. 34 per thruster) over the whole path on the controllers'
//! model — optionally in a known current — with the progress along the path and the timing
//! free, within the inspection limits. Solved by our own `ocp` solver, whose Riccati
//! recursion is linear in the number of stages: the 423 s preset at 0.2 s is 2 115 stages.
//! Its energy is the bound a closed loop is judged against.
//!
//! The mission's duration T is chosen by a golden-section search on E(T) ([`search`]) on a
//! coarser grid; the plan is then solved at full resolution at that T.
#![deny(missing_docs)]
#![allow(clippy::needless_range_loop)]

pub mod check;
pub mod config;
pub mod guess;
pub mod levers;
pub mod refine;
pub mod search;
pub mod solve;
pub mod summary;
pub mod trim;

pub use check::{check_plan, PlanCheck};
pub use config::PlanConfig;
pub use mpc::inspection::PathNlp;
pub use refine::{refine, Refinement};
pub use search::Sample;
pub use solve::Solved;
pub use summary::PlanSummary;

use std::fmt;
use std::time::Instant;

use ocp::{Solver, Start};
use trajectory::PathGeometry;
use uuv::power::PowerModel;
use uuv::{Model, VehicleParams, NX};

/// What a plan is made for: the path, the vehicle, the sea, the time budget.
#[derive(Clone, Debug)]
pub struct Mission {
    /// The path by arc length.
    pub geometry: PathGeometry,
    /// The vehicle.
    pub params: VehicleParams,
    /// A constant current in {I} (m/s), known to the plan.
    pub current_world: [f64; 3],
    /// The time budget (s).
    pub time_budget_s: f64,
}

/// A plan and how it was found.
#[derive(Clone, Debug)]
pub struct PlanOutcome {
    /// The full-resolution solve at the chosen duration (at the budget instead if that one
    /// did not converge and the budget's did).
    pub solved: Solved,
    /// Stages of the full-resolution plan.
    pub stages: usize,
    /// E(T) of the search (on the coarse grid).
    pub search: Vec<Sample>,
    /// The duration search's interval [T_min, T_budget] (s).
    pub interval_s: [f64; 2],
    /// Wall time of the whole planning (s).
    pub solve_time_s: f64,
}

/// Why no plan could be made.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanError {
    /// The vehicle parameters are invalid.
    Vehicle(String),
    /// The solver could not be set up.
    Setup(String),
    /// A value makes no sense.
    Mission(String),
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanError::Vehicle(m) => write!(f, "vehicle: {m}"),
            PlanError::Setup(m) => write!(f, "solver: {m}"),
            PlanError::Mission(m) => write!(f, "mission: {m}"),
        }
    }
}

impl std::error::Error for PlanError {}

/// The starting state: at rest and level on the path's start, heading on the path's.
pub fn start_state(geometry: &PathGeometry) -> [f64; NX] {
    let p = geometry.at(0.0);
    let mut s = [0.0; NX];
    s[..3].copy_from_slice(&p.position);
    s[5] = p.yaw;
    s
}

/// The NLP of `mission` on `stages` stages, its objective scaled as configured.
pub fn mission_nlp(
    config: &PlanConfig,
    mission: &Mission,
    stages: usize,
) -> Result<PathNlp, PlanError> {
    let model =
        Model::controller(&mission.params).map_err(|e| PlanError::Vehicle(e.to_string()))?;
    let mut nlp = config.cost.nlp(
        model,
        &PowerModel::from_params(&mission.params),
        mission.geometry.clone(),
        &config.inspection,
        stages,
        mission.time_budget_s / stages as f64,
        config.grid.substeps,
        start_state(&mission.geometry),
        mission.current_world,
    );
    nlp.set_thrust_unit(config.solver.thrust_unit_n);
    // a curvature without kinks in the corridor's rows: with P″ a solve could cycle with σ on
    // a spline knot (docs/measurements/energy-optimal/bend)
    nlp.set_row_curvature(mpc::inspection::RowCurvature::Bend);
    Ok(nlp)
}

/// The most stages a plan may have (≈ 50 MB of solver memory per 10 000 stages).
pub const MAX_STAGES: usize = 100_000;

/// Stages of the full-resolution plan: ⌈T_budget / stage_s⌉.
pub fn full_stages(config: &PlanConfig, mission: &Mission) -> usize {
    (mission.time_budget_s / config.grid.stage_s - 1e-9)
        .ceil()
        .max(1.0) as usize
}

/// Plan `mission`.
pub fn plan(config: &PlanConfig, mission: &Mission) -> Result<PlanOutcome, PlanError> {
    let started = Instant::now();
    let budget = mission.time_budget_s;
    if !(budget.is_finite() && budget > 0.0) {
        return Err(PlanError::Mission(format!(
            "the time budget must be positive, got {budget} s"
        )));
    }
    let power = PowerModel::from_params(&mission.params);
    let model =
        Model::controller(&mission.params).map_err(|e| PlanError::Vehicle(e.to_string()))?;
    let stages = full_stages(config, mission);
    if stages > MAX_STAGES {
        return Err(PlanError::Mission(format!(
            "{budget} s at grid.stage_s = {} s is {stages} stages, more than {MAX_STAGES}",
            config.grid.stage_s
        )));
    }
    let coarse = stages.div_ceil(config.search.coarse_factor).max(2);
    let length = mission.geometry.length();
    // The search's lower end: a fraction of L at the speed cap, since the corridor lets the
    // vehicle cut the path's corners (in a 0.9 m/s current the preset's cheapest plan is
    // ≈ 408 s long, against L / v_max = 419.07 s; docs/measurements/energy-optimal/duration).
    // Durations below the shortest feasible one are cut off by the search's bisection.
    let t_min = (config.search.shortest_fraction * length / config.inspection.max_ground_speed_mps)
        .min(budget);

    let cap = config.inspection.max_ground_speed_mps;
    // The centre line at the capped timing, lasting `duration`, on `stages` stages.
    let start = |stages: usize, duration: f64| {
        let timing = guess::Timing::new(&mission.geometry, cap, duration);
        let mut z = guess::kinematic(
            &mission.geometry,
            &model,
            &timing,
            stages,
            duration,
            config.inspection.thrust_bound_n,
            &mission.current_world,
        );
        z.iter_mut()
            .for_each(|zk| solve::thrust_to_nlp_unit(zk, config.solver.thrust_unit_n));
        z
    };
    let settings = config.settings();
    let mut fine = mission_nlp(config, mission, stages)?;
    let mut fine_solver =
        Solver::new(&fine, settings.clone()).map_err(|e| PlanError::Setup(e.to_string()))?;
    let (best, samples) = if budget - t_min > config.search.time_tolerance_s {
        // The duration on a coarser grid; the plan then from the coarse solution at that
        // duration, resampled (from the centre line if that solve did not converge).
        let mut nlp = mission_nlp(config, mission, coarse)?;
        let mut solver =
            Solver::new(&nlp, settings).map_err(|e| PlanError::Setup(e.to_string()))?;
        let guess = |t: f64| start(coarse, t);
        let mut search =
            search::Search::new(&mut nlp, &mut solver, power, guess, config.search.max_iter);
        let best = search.minimise(
            t_min,
            budget,
            config.search.time_tolerance_s,
            config.search.min_gain,
        );
        let samples = search.samples();
        let resampled = search.solved(best).is_some_and(|s| s.converged());
        search.restore(best);
        drop(search);
        if resampled {
            let coarse_solver = &solver;
            solve::set_primal(&mut fine_solver, stages, |k| {
                solve::resample(coarse_solver, coarse, stages, k)
            });
        } else {
            let start = start(stages, best);
            solve::set_primal(&mut fine_solver, stages, |k| &start[k]);
        }
        (best, samples)
    } else {
        // No room to choose the duration: the whole budget, from the centre line.
        let start = start(stages, budget);
        solve::set_primal(&mut fine_solver, stages, |k| &start[k]);
        (budget, Vec::new())
    };
    let mut solved = solve::solve(&mut fine, &mut fine_solver, best, Start::Cold, &power);
    if !solved.converged() && best < budget {
        // The search's duration did not solve at full resolution: the whole budget instead,
        // from the centre line (the plan a search that never looked below it would give).
        let start = start(stages, budget);
        solve::set_primal(&mut fine_solver, stages, |k| &start[k]);
        let whole = solve::solve(&mut fine, &mut fine_solver, budget, Start::Cold, &power);
        if whole.converged() {
            solved = whole;
        }
    }
    Ok(PlanOutcome {
        solved,
        stages,
        search: samples,
        interval_s: [t_min, budget],
        solve_time_s: started.elapsed().as_secs_f64(),
    })
}
