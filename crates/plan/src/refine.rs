//! The plan's grid check: the same mission on a grid `factor` times finer, started from the
//! plan itself (interpolated), so that the finer solve stays at the same local optimum and
//! the change of energy measures the time discretisation alone.

use mpc::inspection::Plan;
use ocp::{Solver, Start};
use uuv::power::PowerModel;

use crate::{mission_nlp, solve, Mission, PlanConfig, PlanError, Solved};

/// A finer solve beside the plan.
#[derive(Clone, Debug)]
pub struct Refinement {
    /// Stages of the finer grid.
    pub stages: usize,
    /// Its solve.
    pub solved: Solved,
    /// (E_fine − E_plan) / E_plan.
    pub relative_change: f64,
}

/// Solve `mission` at the plan's duration on `factor` × the plan's stages, from the plan.
pub fn refine(
    config: &PlanConfig,
    mission: &Mission,
    plan: &Plan,
    plan_energy_wh: f64,
    factor: usize,
) -> Result<Refinement, PlanError> {
    let coarse = plan.thrust.len();
    if coarse == 0 || factor < 2 {
        return Err(PlanError::Mission(format!(
            "a refinement needs a plan of at least one stage and a factor ≥ 2 (got {coarse} stages, factor {factor})"
        )));
    }
    let stages = coarse * factor;
    let duration = plan.duration();
    let h = duration / stages as f64;
    let mut nlp = mission_nlp(config, mission, stages)?;
    let mut solver =
        Solver::new(&nlp, config.settings()).map_err(|e| PlanError::Setup(e.to_string()))?;
    solve::set_primal(&mut solver, stages, |k| {
        let t = k as f64 * h;
        let mut z = plan.state_at_time(t).to_vec();
        let sigma = plan.sigma_at_time(t);
        z.push(sigma);
        if k < stages {
            z.extend_from_slice(&plan.thrust_at_time(t + 0.5 * h));
            z.push(((plan.sigma_at_time(t + h) - sigma) / h).max(0.0));
        }
        solve::thrust_to_nlp_unit(&mut z, config.solver.thrust_unit_n);
        z
    });
    let power = PowerModel::from_params(&mission.params);
    let solved = solve::solve(&mut nlp, &mut solver, duration, Start::Cold, &power);
    let relative_change = (solved.energy_wh - plan_energy_wh) / plan_energy_wh;
    Ok(Refinement {
        stages,
        solved,
        relative_change,
    })
}
