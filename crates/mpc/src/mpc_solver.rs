//! One MPC problem and its solver, with the warm start of Algorithm 6.

use ocp::{Settings, SetupError, SolveInfo, Solver, Start};
use uuv::Model;

use crate::case::{cold_start, trajectories};
use crate::formulation::{Formulation, FormulationError};
use crate::nlp::MpcNlp;
use uuv::{NU, NX};

/// How the next solve starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WarmStart {
    /// ζ_k = measured state, f_T = 0, fresh duals (the fixtures' cold start).
    Cold,
    /// The previous solution shifted by one interval (Eq. 18, Alg. 6), primal only (CasADi's).
    ShiftPrimal,
    /// The previous solution shifted, primal and dual.
    ShiftPrimalDual,
}

/// Errors building an MPC solver.
#[derive(Clone, Debug, PartialEq)]
pub enum MpcError {
    /// A formulation value is invalid.
    Formulation(FormulationError),
    /// The solver could not be built.
    Setup(SetupError),
    /// The controller configuration is invalid (field, message).
    Config(String, String),
    /// The vehicle parameters are invalid.
    Vehicle(String),
}

impl std::fmt::Display for MpcError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MpcError::Formulation(e) => write!(f, "controller formulation: {e}"),
            MpcError::Setup(e) => write!(f, "solver: {e}"),
            MpcError::Config(field, m) => write!(f, "controller configuration: `{field}`: {m}"),
            MpcError::Vehicle(m) => write!(f, "vehicle: {m}"),
        }
    }
}

impl std::error::Error for MpcError {}

/// The paper's NLP with a solver sized for it. All memory is allocated here.
#[derive(Clone, Debug)]
pub struct MpcSolver {
    nlp: MpcNlp,
    solver: Solver,
    has_solution: bool,
}

impl MpcSolver {
    /// Build the NLP for `model` and `form`, and its solver.
    pub fn new(model: Model, form: Formulation, settings: Settings) -> Result<Self, MpcError> {
        let nlp = MpcNlp::new(model, form).map_err(MpcError::Formulation)?;
        let solver = Solver::new(&nlp, settings).map_err(MpcError::Setup)?;
        Ok(MpcSolver {
            nlp,
            solver,
            has_solution: false,
        })
    }

    /// The NLP (to set parameters).
    pub fn nlp_mut(&mut self) -> &mut MpcNlp {
        &mut self.nlp
    }

    /// The NLP.
    pub fn nlp(&self) -> &MpcNlp {
        &self.nlp
    }

    /// The solver.
    pub fn solver(&self) -> &Solver {
        &self.solver
    }

    /// The solver, mutable (settings, iterate).
    pub fn solver_mut(&mut self) -> &mut Solver {
        &mut self.solver
    }

    /// Solve for the measured state `s_init` (already set in the NLP with the target).
    pub fn solve(&mut self, warm: WarmStart) -> SolveInfo {
        let s_init = self.initial_state();
        let start = match (warm, self.has_solution) {
            (WarmStart::ShiftPrimal, true) => {
                self.shift();
                Start::WarmPrimal
            }
            (WarmStart::ShiftPrimalDual, true) => {
                self.shift();
                Start::WarmPrimalDual
            }
            _ => {
                cold_start(&self.nlp, &mut self.solver, &s_init);
                Start::Cold
            }
        };
        // The real-time iteration needs a converged point to iterate from: a cold start is
        // solved fully.
        let rti = self.solver.settings().real_time_iteration;
        if rti && start == Start::Cold {
            let mut full = self.solver.settings().clone();
            full.real_time_iteration = false;
            let _ = self.solver.set_settings(full.clone());
            let info = self.solver.solve(&self.nlp, start);
            full.real_time_iteration = true;
            let _ = self.solver.set_settings(full);
            self.has_solution = info.status.is_success();
            return info;
        }
        let info = self.solver.solve(&self.nlp, start);
        self.has_solution = info.status.is_success() || info.status == ocp::Status::RealTimeStep;
        info
    }

    /// The previous solution moved on by one control period: one stage on a uniform grid,
    /// on a non-uniform one the fraction Δt/h of the later stages (interpolated).
    fn shift(&mut self) {
        let form = self.nlp.formulation();
        match form.stage_interval {
            None => self.solver.shift_stages(),
            Some(h) => {
                let alpha = form.interval / h;
                self.solver.shift_stages_by(alpha);
            }
        }
    }

    /// Forget the previous solution: the next solve starts cold.
    pub fn reset(&mut self) {
        self.has_solution = false;
    }

    fn initial_state(&self) -> [f64; NX] {
        let mut x = [0.0; NX];
        ocp::OcpProblem::initial_state(&self.nlp, &mut x);
        x
    }

    /// f_T(k) of the current solution (k < N_c).
    pub fn thrust(&self, k: usize) -> [f64; NU] {
        let lay = self.solver.layout();
        let o = lay.z(k).start + self.nlp.thrust_offset(k);
        self.solver.iterate().z[o..o + NU]
            .try_into()
            .expect("6 thrusts")
    }

    /// Predicted state ζ(k) of the current solution.
    pub fn predicted_state(&self, k: usize) -> [f64; NX] {
        self.solver.state(k)[..NX].try_into().expect("12 states")
    }

    /// X (12 × (N_p+1)) and U (6 × N_c) of the current solution.
    pub fn trajectories(&self) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        trajectories(&self.nlp, &self.solver)
    }
}
