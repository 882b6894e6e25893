//! The paper's MPC NLP (Eqs. 18–26, Algorithms 1–4) as a multi-stage OCP for the `ocp` solver.
//!
//! Direct multiple shooting with RK4 intervals. Two features of the paper do not fit the
//! plain stage form and are expressed by augmenting the stage state:
//! - move blocking (N_c < N_p): for k ≥ N_c the held thrust ū = f_T(N_c − 1) is carried in
//!   the state, x̃_k = [ζ_k; ū], and those stages have no input;
//! - the thrust-rate cost Δf_T(k) = f_T(k) − f_T(k − 1) (EO-MPC2/3): for 1 ≤ k < N_c the
//!   previous thrust is carried, x̃_k = [ζ_k; f_T(k − 1)].
//!
//! The carried part is copied by the dynamics, so the solver sees an ordinary OCP whose
//! stage dimensions differ (12 or 18 states, 6 or 0 inputs).

mod problem;

use ocp::EvalError;
use uuv::{Model, NU, NX};

use crate::formulation::{Formulation, FormulationError, RateReference, Terminal};
use crate::interval_cache::SharedCache;

/// Where stage k finds the thrust it applies and the one before it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Stage {
    nx: usize,
    nu: usize,
    ng: usize,
    /// Offset of f_T(k) in z_k = (x̃_k, u_k).
    thrust: usize,
    /// Offset of f_T(k − 1) in z_k if it is a variable (carried), None if it is a parameter.
    previous: Option<usize>,
    /// Whether Δf_T(k) is penalised at this stage.
    rate_cost: bool,
}

/// The NLP of one MPC step. Parameters (initial state, reference, previous thrust, bound
/// relaxation) change between solves; the dimensions do not.
#[derive(Clone, Debug)]
pub struct MpcNlp {
    model: Model,
    form: Formulation,
    /// B_T row-major: b_t[row][thruster].
    b_t: [[f64; NU]; NU],
    power_cost: bool,
    stages: Vec<Stage>,
    s_init: [f64; NX],
    /// Target state per stage, k = 0..=N_p.
    targets: Vec<[f64; NX]>,
    f_prev: [f64; NU],
    state_relax: f64,
    thrust_bound: f64,
    /// The estimated disturbance as a thrust added to f_T in the prediction (none: still
    /// water, the study).
    disturbance_thrust: Option<[f64; NU]>,
    /// The thrust the R term pulls toward (none: zero thrust, the study).
    thrust_target: Option<[f64; NU]>,
    /// The intervals' derivatives of the latest evaluations, reused when a warm start meets
    /// the same inputs again (`interval_cache`).
    cache: SharedCache,
}

impl MpcNlp {
    /// The NLP for a controller model (diagonal added mass, no current) and a formulation.
    pub fn new(model: Model, form: Formulation) -> Result<Self, FormulationError> {
        form.validate()?;
        let bt = model.allocation();
        let mut b_t = [[0.0; NU]; NU];
        for (r, row) in b_t.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = bt[(r, c)];
            }
        }
        let (np, nc) = (form.prediction_horizon, form.control_horizon);
        let rate_cost = form.variant.has_rate_cost();
        let power_constraint = form.has_power_constraint();
        let stages = (0..=np)
            .map(|k| {
                let ng = if k < np {
                    usize::from(power_constraint)
                } else if form.terminal == Terminal::Hard {
                    NX
                } else {
                    0
                };
                if k == np {
                    Stage {
                        nx: NX,
                        nu: 0,
                        ng,
                        thrust: 0,
                        previous: None,
                        rate_cost: false,
                    }
                } else if k < nc {
                    let carries_prev = k >= 1 && rate_cost;
                    let nx = if carries_prev { NX + NU } else { NX };
                    Stage {
                        nx,
                        nu: NU,
                        ng,
                        thrust: nx,
                        previous: if carries_prev { Some(NX) } else { None },
                        rate_cost,
                    }
                } else {
                    Stage {
                        nx: NX + NU,
                        nu: 0,
                        ng,
                        thrust: NX,
                        previous: None,
                        rate_cost: false,
                    }
                }
            })
            .collect();
        let thrust_bound = form.thrust_bound;
        Ok(MpcNlp {
            power_cost: form.variant.has_power_cost(),
            stages,
            s_init: [0.0; NX],
            targets: vec![[0.0; NX]; np + 1],
            f_prev: [0.0; NU],
            state_relax: 1.0,
            thrust_bound,
            disturbance_thrust: None,
            thrust_target: None,
            b_t,
            model,
            cache: SharedCache::new(2 * np),
            form,
        })
    }

    /// The formulation.
    pub fn formulation(&self) -> &Formulation {
        &self.form
    }

    /// The controller model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Set the measured initial state ζ(0).
    pub fn set_initial_state(&mut self, s: &[f64; NX]) {
        self.s_init = *s;
    }

    /// Use one target for every stage (the paper).
    pub fn set_constant_target(&mut self, target: &[f64; NX]) {
        self.targets.iter_mut().for_each(|t| *t = *target);
    }

    /// Set the target of stage k (0 ≤ k ≤ N_p) for a per-stage reference.
    pub fn set_stage_target(&mut self, k: usize, target: &[f64; NX]) {
        self.targets[k] = *target;
    }

    /// The previously applied thrust (used by Δf_T at k = 0 when the reference is `Previous`).
    pub fn set_previous_thrust(&mut self, f: &[f64; NU]) {
        self.f_prev = *f;
    }

    /// The estimated disturbance's equivalent thrust (N), added to f_T in the dynamics only
    /// (costs and constraints see the commanded thrust); none for still water.
    pub fn set_disturbance_thrust(&mut self, f: Option<[f64; NU]>) {
        self.disturbance_thrust = f;
    }

    /// The disturbance's equivalent thrust in the dynamics (none: still water).
    pub fn disturbance_thrust(&self) -> Option<[f64; NU]> {
        self.disturbance_thrust
    }

    /// The thrust f_s the R term pulls toward, (f_T − f_s)ᵀR(f_T − f_s); none: f_TᵀRf_T.
    pub fn set_thrust_target(&mut self, f: Option<[f64; NU]>) {
        self.thrust_target = f;
    }

    /// The thrust the model integrates: f_T plus the disturbance's equivalent.
    fn model_thrust(&self, f: &[f64; NU]) -> [f64; NU] {
        crate::sea::with_disturbance(f, self.disturbance_thrust.as_ref())
    }

    /// Relax the bounds (Algorithm 5): positions by `state_factor`, thrust to `thrust_bound`.
    pub fn set_relaxation(&mut self, state_factor: f64, thrust_bound: f64) {
        self.state_relax = state_factor;
        self.thrust_bound = thrust_bound;
    }

    /// The thrust bound in use.
    pub fn thrust_bound(&self) -> f64 {
        self.thrust_bound
    }

    /// Offset of f_T(k) in z_k: where the solver's stage k stores the thrust it applies.
    pub fn thrust_offset(&self, k: usize) -> usize {
        self.stages[k].thrust
    }

    /// System-level power p(f_T, ν) = f_Tᵀ B_Tᵀ ν (Eq. 20).
    pub fn system_power(&self, f: &[f64], nu: &[f64]) -> f64 {
        let mut p = 0.0;
        for (row, nu_r) in self.b_t.iter().zip(nu) {
            for (b, fi) in row.iter().zip(f) {
                p += b * fi * nu_r;
            }
        }
        p
    }

    fn previous_thrust<'a>(&'a self, st: &Stage, z: &'a [f64]) -> &'a [f64] {
        match st.previous {
            Some(o) => &z[o..o + NU],
            None => match self.form.rate_reference {
                RateReference::Previous => &self.f_prev,
                RateReference::Zero => &[0.0; NU],
            },
        }
    }

    fn r_delta(&self, i: usize) -> f64 {
        self.form.gamma2 * self.form.r[i]
    }

    /// (ζ, f_T) of stage k's z_k.
    fn interval_input(&self, k: usize, x: &[f64], u: &[f64]) -> ([f64; NX], [f64; NU]) {
        let st = &self.stages[k];
        let (z, _) = stage_vector(x, u);
        let zeta: [f64; NX] = z[..NX].try_into().expect("12 states");
        let f: [f64; NU] = z[st.thrust..st.thrust + NU].try_into().expect("6 thrusts");
        (zeta, f)
    }

    /// ζ⁺ into `next[..NX]` and ∂x_{k+1}/∂z_k (column-major, `nx_{k+1} × nz_k`) into `jac`,
    /// with the carried thrust's identity rows of an augmented next stage.
    fn write_interval_jacobian(
        &self,
        k: usize,
        ij: &uuv::IntervalJacobian,
        next: &mut [f64],
        jac: &mut [f64],
    ) {
        let st = &self.stages[k];
        let nz = st.nx + st.nu;
        let nxn = self.stages[k + 1].nx;
        next[..NX].copy_from_slice(&ij.x_next);
        jac[..nxn * nz].iter_mut().for_each(|v| *v = 0.0);
        for c in 0..NX {
            for r in 0..NX {
                jac[c * nxn + r] = ij.a[(r, c)];
            }
        }
        for c in 0..NU {
            for r in 0..NX {
                jac[(st.thrust + c) * nxn + r] = ij.b[(r, c)];
            }
        }
        if nxn > NX {
            for c in 0..NU {
                jac[(st.thrust + c) * nxn + NX + c] = 1.0;
            }
        }
    }

    /// Add the interval's 18×18 ∇²(λᵀF) (order (ζ, f_T)) to stage k's `nz × nz` block.
    fn add_interval_hessian(&self, k: usize, h: &uuv::IntervalHessian, hess: &mut [f64]) {
        let st = &self.stages[k];
        let nz = st.nx + st.nu;
        let map = |i: usize| if i < NX { i } else { st.thrust + i - NX };
        for j in 0..NX + NU {
            for i in 0..NX + NU {
                let v = h[(i, j)];
                if v != 0.0 {
                    hess[map(j) * nz + map(i)] += v;
                }
            }
        }
    }

    /// The RK4 interval's step and substeps.
    /// Shooting interval k's length and RK4 substeps.
    fn interval_steps(&self, k: usize) -> (f64, usize) {
        (self.form.interval_of(k), self.form.substeps)
    }

    /// The weight of stage k's running cost on a non-uniform grid, Δt_k / h (the cost is a
    /// sum over intervals standing for an integral, so a short first interval weighs less);
    /// none on a uniform grid (every weight 1, the study).
    fn stage_weight(&self, k: usize) -> Option<f64> {
        self.form
            .stage_interval
            .map(|h| self.form.interval_of(k) / h)
    }

    /// Lookups and hits of the interval memo since the NLP was built.
    pub fn interval_cache_stats(&self) -> (u64, u64) {
        let c = self.cache.lock();
        (c.lookups, c.hits)
    }

    /// The carried thrust of an augmented next stage, then a finiteness check of x_{k+1}.
    fn finish_next(&self, k: usize, f: &[f64; NU], next: &mut [f64]) -> Result<(), EvalError> {
        let nxn = self.stages[k + 1].nx;
        if nxn > NX {
            next[NX..NX + NU].copy_from_slice(f);
        }
        if next[..nxn].iter().any(|v| !v.is_finite()) {
            return Err(EvalError {
                function: "dynamics",
                stage: k,
                message: "non-finite state".into(),
            });
        }
        Ok(())
    }
}

/// z_k assembled from the solver's (x, u) split into a fixed buffer.
pub(crate) fn stage_vector(x: &[f64], u: &[f64]) -> ([f64; NX + 2 * NU], usize) {
    let mut z = [0.0; NX + 2 * NU];
    z[..x.len()].copy_from_slice(x);
    z[x.len()..x.len() + u.len()].copy_from_slice(u);
    (z, x.len() + u.len())
}
