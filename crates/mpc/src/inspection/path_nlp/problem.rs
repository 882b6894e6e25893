//! [`PathNlp`] as the solver's [`OcpProblem`]: the stages' bounds, the dynamics (RK4 of the
//! controllers' model, and σ advancing at the progress rate) with their derivatives, the
//! energy cost and its Hessian, and the inequality rows (in `rows.rs`).

use super::{Ending, PathNlp, END_TOLERANCE, IDX, INPUTS, PROGRESS_RATE, SIGMA, STATES, THRUST};
use crate::inspection::regularisation::REG_COLS;
use crate::inspection::CorridorPoint;
use ocp::{EvalError, OcpProblem, StageDims};
use uuv::{NU, NX};

impl OcpProblem for PathNlp {
    fn horizon(&self) -> usize {
        self.stages
    }

    fn dims(&self, k: usize) -> StageDims {
        StageDims {
            nx: STATES,
            nu: if self.terminal(k) { 0 } else { INPUTS },
            ng: self.row_count(k),
        }
    }

    fn initial_state(&self, x0: &mut [f64]) {
        x0[..NX].copy_from_slice(&self.start);
        x0[SIGMA] = self.start_sigma;
    }

    fn bounds(&self, k: usize, lower: &mut [f64], upper: &mut [f64]) {
        lower.iter_mut().for_each(|v| *v = f64::NEG_INFINITY);
        upper.iter_mut().for_each(|v| *v = f64::INFINITY);
        // A receding horizon's x_0 is the measurement, held by x_0 = x̂: a bound on it could
        // only make the problem infeasible when the plant is past it.
        if !(k == 0 && self.ending == Ending::Open) {
            let a = self.attitude_bound;
            for i in [3, 4] {
                lower[i] = -a;
                upper[i] = a;
            }
        }
        let length = self.geometry.length();
        lower[SIGMA] = -1.0;
        upper[SIGMA] = length + 1.0;
        if self.ending == Ending::Open {
            upper[SIGMA] = f64::INFINITY;
        }
        if self.terminal(k) && self.ending == Ending::AtRest {
            lower[SIGMA] = length - END_TOLERANCE;
            for i in 6..NX {
                lower[i] = -END_TOLERANCE;
                upper[i] = END_TOLERANCE;
            }
        }
        if !self.terminal(k) {
            for j in 0..NU {
                lower[THRUST + j] = -self.limits.thrust_bound_n / self.thrust_unit;
                upper[THRUST + j] = self.limits.thrust_bound_n / self.thrust_unit;
            }
            lower[PROGRESS_RATE] = 0.0;
            upper[PROGRESS_RATE] = self.max_progress_rate;
        }
    }

    fn path_bounds(&self, k: usize, lower: &mut [f64], upper: &mut [f64]) {
        self.row_bounds(k, lower, upper);
    }

    fn dynamics(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        next: &mut [f64],
        jac: Option<&mut [f64]>,
    ) -> Result<(), EvalError> {
        let (zeta, f) = self.zeta_model_thrust(x, u);
        let (model, h, n, c) = (&self.model, self.h, self.substeps, &self.current);
        match jac {
            None => next[..NX]
                .copy_from_slice(&uuv::rk4::interval_in_current(model, &zeta, &f, h, n, c)),
            Some(jac) => {
                let ij = uuv::rk4::interval_jacobian_in_current(model, &zeta, &f, h, n, c);
                self.write_jacobian(&ij, next, jac);
            }
        }
        self.progress(k, x, u, next)
    }

    fn dynamics_with_hessian(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        m: &[f64],
        next: &mut [f64],
        jac: &mut [f64],
        hess: &mut [f64],
    ) -> Result<bool, EvalError> {
        let (zeta, f) = self.zeta_model_thrust(x, u);
        let lambda: [f64; NX] = m[..NX].try_into().expect("12 multipliers");
        let (ij, h) = uuv::rk4::interval_jacobian_hessian_in_current(
            &self.model,
            &zeta,
            &f,
            self.h,
            self.substeps,
            &lambda,
            &self.current,
        );
        self.write_jacobian(&ij, next, jac);
        add_interval_hessian(&h, hess, self.thrust_unit);
        self.progress(k, x, u, next)?;
        Ok(true)
    }

    fn add_dynamics_hessian(
        &self,
        _k: usize,
        x: &[f64],
        u: &[f64],
        m: &[f64],
        hess: &mut [f64],
    ) -> Result<bool, EvalError> {
        let (zeta, f) = self.zeta_model_thrust(x, u);
        let lambda: [f64; NX] = m[..NX].try_into().expect("12 multipliers");
        let h = uuv::rk4::interval_hessian_in_current(
            &self.model,
            &zeta,
            &f,
            self.h,
            self.substeps,
            &lambda,
            &self.current,
        );
        add_interval_hessian(&h, hess, self.thrust_unit);
        Ok(true)
    }

    fn cost(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        grad: Option<&mut [f64]>,
    ) -> Result<f64, EvalError> {
        let z = Self::stage_vector(x, u);
        let nz = x.len() + u.len();
        let mut grad = grad;
        if let Some(g) = grad.as_deref_mut() {
            g[..nz].iter_mut().for_each(|v| *v = 0.0);
        }
        let mut value = 0.0;
        if k > 0 {
            let c = CorridorPoint::at(&self.geometry, IDX, &z, self.row_curvature);
            let (v, g_reg, _) = self.weights.eval(&c, c.heading_error(IDX, &z));
            value += self.w() * v;
            if let Some(g) = grad.as_deref_mut() {
                for (a, col) in REG_COLS.iter().enumerate() {
                    g[*col] += self.w() * g_reg[a];
                }
            }
        }
        let (v, d1, _) = self.progress_terms(k, z[SIGMA]);
        value += v;
        if let Some(g) = grad.as_deref_mut() {
            g[SIGMA] += d1;
        }
        let pull = self.position_pull(k, &z[..3]);
        if let Some((v, d1, _)) = pull {
            value += v;
            if let Some(g) = grad.as_deref_mut() {
                (0..3).for_each(|i| g[i] += d1[i]);
            }
        }
        if !self.terminal(k) {
            for j in 0..NU {
                let (p, dp, _) = self.power.eval(z[THRUST + j] * self.thrust_unit);
                value += self.w() * p;
                if let Some(g) = grad.as_deref_mut() {
                    g[THRUST + j] += self.w() * dp * self.thrust_unit;
                }
            }
        }
        if !value.is_finite() {
            return Err(EvalError {
                function: "cost",
                stage: k,
                message: "non-finite energy".into(),
            });
        }
        Ok(value)
    }

    /// Exact for the energy; Gauss–Newton for the regularisation.
    fn add_cost_hessian(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        hess: &mut [f64],
    ) -> Result<(), EvalError> {
        let z = Self::stage_vector(x, u);
        let nz = x.len() + u.len();
        let at = |r: usize, c: usize| c * nz + r;
        if k > 0 {
            let c = CorridorPoint::at(&self.geometry, IDX, &z, self.row_curvature);
            let (_, _, h_reg) = self.weights.eval(&c, c.heading_error(IDX, &z));
            for (a, ca) in REG_COLS.iter().enumerate() {
                for (b, cb) in REG_COLS.iter().enumerate() {
                    hess[at(*ca, *cb)] += self.w() * h_reg[a][b];
                }
            }
        }
        hess[at(SIGMA, SIGMA)] += self.progress_terms(k, z[SIGMA]).2;
        let pull = self.position_pull(k, &z[..3]);
        if let Some((_, _, d2)) = pull {
            for (a, row) in d2.iter().enumerate() {
                (0..3).for_each(|b| hess[at(a, b)] += row[b]);
            }
        }
        if !self.terminal(k) {
            for j in 0..NU {
                let (_, _, d2) = self.power.eval(z[THRUST + j] * self.thrust_unit);
                let unit2 = self.thrust_unit * self.thrust_unit;
                hess[at(THRUST + j, THRUST + j)] += self.w() * d2 * unit2;
            }
        }
        Ok(())
    }

    fn path(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        g: &mut [f64],
        jac: Option<&mut [f64]>,
    ) -> Result<(), EvalError> {
        self.rows(k, x, u, g, jac);
        Ok(())
    }

    fn add_path_hessian(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        m: &[f64],
        hess: &mut [f64],
    ) -> Result<(), EvalError> {
        self.add_rows_hessian(k, x, u, m, hess);
        Ok(())
    }
}

/// Add the interval's 18×18 ∇²(λᵀF) (order (ζ, f), f in newtons) to a stage's nz × nz block,
/// whose thrusts are f / `unit`.
fn add_interval_hessian(h: &uuv::IntervalHessian, hess: &mut [f64], unit: f64) {
    let nz = STATES + INPUTS;
    let map = |i: usize| if i < NX { i } else { THRUST + i - NX };
    let scale = |i: usize| if i < NX { 1.0 } else { unit };
    for j in 0..NX + NU {
        for i in 0..NX + NU {
            let v = h[(i, j)] * scale(i) * scale(j);
            if v != 0.0 {
                hess[map(j) * nz + map(i)] += v;
            }
        }
    }
}
