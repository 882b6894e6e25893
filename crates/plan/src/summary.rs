//! What `eompc plan --json` prints and `plan.json` holds: the plan's energy and duration, how
//! the solve went, the KKT residuals recomputed outside the solver, the limits checked from
//! the plan alone, and the grid check when it was run.

use serde::Serialize;

use crate::refine::Refinement;
use crate::{Mission, PlanCheck, PlanConfig, PlanOutcome};

/// One plan, summarised.
#[derive(Clone, Debug, Serialize)]
pub struct PlanSummary {
    /// Σ_k h Σ_j P_j(f_k), Eq. 34 per thruster, unsmoothed (Wh).
    pub energy_wh: f64,
    /// The plan's duration (s).
    pub duration_s: f64,
    /// The time budget (s).
    pub time_budget_s: f64,
    /// Path length (m).
    pub path_length_m: f64,
    /// Energy per metre of path (Wh/m).
    pub energy_per_metre_wh: f64,
    /// Stages of the plan.
    pub stages: usize,
    /// Wall time of the planning, search and solve (s).
    pub solve_time_s: f64,
    /// The solver's final status.
    pub status: String,
    /// Its iterations.
    pub iterations: usize,
    /// max(relative stationarity, primal infeasibility, complementarity), recomputed from the
    /// problem's functions at the solver's point.
    pub kkt_residual: f64,
    /// ‖∇L‖∞ / max(1, ‖∇f‖∞).
    pub kkt_stationarity_relative: f64,
    /// Largest constraint violation.
    pub kkt_primal: f64,
    /// Largest complementarity product.
    pub kkt_complementarity: f64,
    /// The limits, measured on the plan without the solver.
    pub max_cross_track_m: f64,
    /// Largest speed over ground (m/s).
    pub max_ground_speed_mps: f64,
    /// Largest heading error at the progress point (degrees).
    pub max_heading_error_deg: f64,
    /// Largest |roll|, |pitch| (degrees).
    pub max_roll_pitch_deg: f64,
    /// Largest |f_j| (N).
    pub max_thrust_n: f64,
    /// Largest re-integration defect of a stage.
    pub max_defect: f64,
    /// Limits broken (empty when none).
    pub violations: Vec<String>,
    /// The current the plan knows (world frame, m/s).
    pub current_world_mps: [f64; 3],
    /// E(T) of the duration search: (T s, E Wh) on the coarse grid.
    pub search: Vec<[f64; 2]>,
    /// The grid check, when run.
    pub refinement: Option<RefinementSummary>,
}

/// The grid check.
#[derive(Clone, Debug, Serialize)]
pub struct RefinementSummary {
    /// Stages of the finer grid.
    pub stages: usize,
    /// Its energy (Wh).
    pub energy_wh: f64,
    /// (E_fine − E) / E.
    pub relative_change: f64,
    /// Its solver status.
    pub status: String,
    /// Its KKT residual, as [`PlanSummary::kkt_residual`].
    pub kkt_residual: f64,
}

/// A plan's KKT residual as reported: the largest of the relative stationarity, the primal and
/// the complementarity residuals, recomputed outside the solver.
pub fn kkt_residual(k: &ocp::KktReport) -> f64 {
    k.stationarity_relative.max(k.primal).max(k.complementarity)
}

impl PlanSummary {
    /// The summary of `outcome` checked as `check`.
    pub fn new(
        config: &PlanConfig,
        mission: &Mission,
        outcome: &PlanOutcome,
        check: &PlanCheck,
        refinement: Option<&Refinement>,
    ) -> PlanSummary {
        let s = &outcome.solved;
        let length = mission.geometry.length();
        PlanSummary {
            energy_wh: s.energy_wh,
            duration_s: s.duration_s,
            time_budget_s: mission.time_budget_s,
            path_length_m: length,
            energy_per_metre_wh: s.energy_wh / length,
            stages: outcome.stages,
            solve_time_s: outcome.solve_time_s,
            status: format!("{:?}", s.info.status),
            iterations: s.info.iterations,
            kkt_residual: kkt_residual(&s.kkt),
            kkt_stationarity_relative: s.kkt.stationarity_relative,
            kkt_primal: s.kkt.primal,
            kkt_complementarity: s.kkt.complementarity,
            max_cross_track_m: check.max_cross_track_m,
            max_ground_speed_mps: check.max_ground_speed_mps,
            max_heading_error_deg: check.max_heading_error_deg,
            max_roll_pitch_deg: check.max_roll_pitch_deg,
            max_thrust_n: check.max_thrust_n,
            max_defect: check.max_defect,
            violations: check.violations(&config.inspection, mission.time_budget_s, 1e-6),
            current_world_mps: mission.current_world,
            search: outcome
                .search
                .iter()
                .map(|p| [p.duration_s, p.energy_wh])
                .collect(),
            refinement: refinement.map(|r| RefinementSummary {
                stages: r.stages,
                energy_wh: r.solved.energy_wh,
                relative_change: r.relative_change,
                status: format!("{:?}", r.solved.info.status),
                kkt_residual: kkt_residual(&r.solved.kkt),
            }),
        }
    }
}
