//! The paper's NLP seen by the solver: dimensions, bounds, dynamics with their derivatives,
//! the stage costs (Eqs. 19–25) and the path constraints (the power bound, the terminal
//! equality), each with its gradient and Hessian.

use ocp::{EvalError, OcpProblem, StageDims};
use uuv::{NU, NX};

use super::{stage_vector, MpcNlp};

impl OcpProblem for MpcNlp {
    fn horizon(&self) -> usize {
        self.form.prediction_horizon
    }

    fn dims(&self, k: usize) -> StageDims {
        let s = &self.stages[k];
        StageDims {
            nx: s.nx,
            nu: s.nu,
            ng: s.ng,
        }
    }

    fn initial_state(&self, x0: &mut [f64]) {
        x0.copy_from_slice(&self.s_init);
    }

    fn bounds(&self, k: usize, lower: &mut [f64], upper: &mut [f64]) {
        let st = &self.stages[k];
        let pb = self.form.position_bound * self.state_relax;
        for i in 0..3 {
            lower[i] = -pb;
            upper[i] = pb;
        }
        for i in 0..st.nu {
            lower[st.nx + i] = -self.thrust_bound;
            upper[st.nx + i] = self.thrust_bound;
        }
    }

    fn path_bounds(&self, k: usize, lower: &mut [f64], upper: &mut [f64]) {
        if k < self.form.prediction_horizon {
            lower[0] = self.form.power_min;
            upper[0] = self.form.power_max;
        } else {
            lower.copy_from_slice(&self.targets[k]);
            upper.copy_from_slice(&self.targets[k]);
        }
    }

    fn dynamics(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        next: &mut [f64],
        jac: Option<&mut [f64]>,
    ) -> Result<(), EvalError> {
        let (zeta, f) = self.interval_input(k, x, u);
        let fm = self.model_thrust(&f);
        let (dt, n) = self.interval_steps(k);
        match jac {
            None => {
                let xn = uuv::interval(&self.model, &zeta, &fm, dt, n);
                next[..NX].copy_from_slice(&xn);
            }
            Some(jac) => {
                let ij = self
                    .cache
                    .jacobian(&self.model, &zeta, &fm, self.interval_steps(k));
                self.write_interval_jacobian(k, &ij, next, jac);
            }
        }
        self.finish_next(k, &f, next)
    }

    fn as_sync(&self) -> Option<&(dyn OcpProblem + Sync)> {
        Some(self)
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
        let (zeta, f) = self.interval_input(k, x, u);
        let lambda: [f64; NX] = m[..NX].try_into().expect("12 multipliers");
        let fm = self.model_thrust(&f);
        let (ij, h) =
            self.cache
                .jacobian_hessian(&self.model, &zeta, &fm, &lambda, self.interval_steps(k));
        self.write_interval_jacobian(k, &ij, next, jac);
        self.add_interval_hessian(k, &h, hess);
        self.finish_next(k, &f, next)?;
        Ok(true)
    }

    fn cost(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        grad: Option<&mut [f64]>,
    ) -> Result<f64, EvalError> {
        let st = &self.stages[k];
        let (z, nz) = stage_vector(x, u);
        let target = &self.targets[k];
        let terminal = k == self.form.prediction_horizon;
        let scale = if terminal { self.form.gamma3 } else { 1.0 };
        let mut grad = grad;
        if let Some(g) = grad.as_deref_mut() {
            g[..nz].iter_mut().for_each(|v| *v = 0.0);
        }
        let mut value = 0.0;
        // eᵀQe (Q_f = γ₃Q at the terminal stage)
        for i in 0..NX {
            let e = target[i] - z[i];
            let q = scale * self.form.q[i];
            value += q * e * e;
            if let Some(g) = grad.as_deref_mut() {
                g[i] -= 2.0 * q * e;
            }
        }
        if terminal {
            return Ok(value);
        }
        let f = &z[st.thrust..st.thrust + NU];
        // f_TᵀRf_T, or (f_T − f_s)ᵀR(f_T − f_s) toward an offset-free target
        for i in 0..NU {
            let d = match &self.thrust_target {
                None => f[i],
                Some(fs) => f[i] - fs[i],
            };
            value += self.form.r[i] * d * d;
            if let Some(g) = grad.as_deref_mut() {
                g[st.thrust + i] += 2.0 * self.form.r[i] * d;
            }
        }
        // γ₁ p(f_T, ν) (Eq. 20, 21)
        if self.power_cost {
            let nu = &z[6..NX];
            let g1 = self.form.gamma1;
            value += g1 * self.system_power(f, nu);
            if let Some(g) = grad.as_deref_mut() {
                for r in 0..NU {
                    for c in 0..NU {
                        g[6 + r] += g1 * self.b_t[r][c] * f[c];
                        g[st.thrust + c] += g1 * self.b_t[r][c] * nu[r];
                    }
                }
            }
        }
        // Δf_Tᵀ R_δ Δf_T (Eq. 24, 25)
        if st.rate_cost {
            let prev = self.previous_thrust(st, &z);
            for i in 0..NU {
                let d = f[i] - prev[i];
                let w = self.r_delta(i);
                value += w * d * d;
                if let Some(g) = grad.as_deref_mut() {
                    g[st.thrust + i] += 2.0 * w * d;
                    if let Some(o) = st.previous {
                        g[o + i] -= 2.0 * w * d;
                    }
                }
            }
        }
        if let Some(w) = self.stage_weight(k) {
            value *= w;
            if let Some(g) = grad {
                g[..nz].iter_mut().for_each(|v| *v *= w);
            }
        }
        Ok(value)
    }

    fn add_cost_hessian(
        &self,
        k: usize,
        _x: &[f64],
        _u: &[f64],
        hess: &mut [f64],
    ) -> Result<(), EvalError> {
        let st = &self.stages[k];
        let nz = st.nx + st.nu;
        let terminal = k == self.form.prediction_horizon;
        let scale = if terminal { self.form.gamma3 } else { 1.0 };
        let weight = if terminal { None } else { self.stage_weight(k) };
        let mut add = |i: usize, j: usize, v: f64| {
            hess[j * nz + i] += match weight {
                None => v,
                Some(w) => w * v,
            }
        };
        for i in 0..NX {
            add(i, i, 2.0 * scale * self.form.q[i]);
        }
        if terminal {
            return Ok(());
        }
        let t = st.thrust;
        for i in 0..NU {
            add(t + i, t + i, 2.0 * self.form.r[i]);
        }
        if self.power_cost {
            let g1 = self.form.gamma1;
            for r in 0..NU {
                for c in 0..NU {
                    add(6 + r, t + c, g1 * self.b_t[r][c]);
                    add(t + c, 6 + r, g1 * self.b_t[r][c]);
                }
            }
        }
        if st.rate_cost {
            for i in 0..NU {
                let w = 2.0 * self.r_delta(i);
                add(t + i, t + i, w);
                if let Some(o) = st.previous {
                    add(o + i, o + i, w);
                    add(o + i, t + i, -w);
                    add(t + i, o + i, -w);
                }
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
        let st = &self.stages[k];
        let (z, nz) = stage_vector(x, u);
        if k == self.form.prediction_horizon {
            // Terminal equality ζ(N_p) = ζ_d.
            g[..NX].copy_from_slice(&z[..NX]);
            if let Some(j) = jac {
                j[..NX * nz].iter_mut().for_each(|v| *v = 0.0);
                for i in 0..NX {
                    j[i * NX + i] = 1.0;
                }
            }
            return Ok(());
        }
        // p(f_T, ν) (Eq. 20)
        let f = &z[st.thrust..st.thrust + NU];
        let nu = &z[6..NX];
        g[0] = self.system_power(f, nu);
        if let Some(j) = jac {
            j[..nz].iter_mut().for_each(|v| *v = 0.0);
            for r in 0..NU {
                for c in 0..NU {
                    j[6 + r] += self.b_t[r][c] * f[c];
                    j[st.thrust + c] += self.b_t[r][c] * nu[r];
                }
            }
        }
        Ok(())
    }

    fn add_path_hessian(
        &self,
        k: usize,
        _x: &[f64],
        _u: &[f64],
        m: &[f64],
        hess: &mut [f64],
    ) -> Result<(), EvalError> {
        if k == self.form.prediction_horizon || m.is_empty() {
            return Ok(());
        }
        let st = &self.stages[k];
        let nz = st.nx + st.nu;
        for r in 0..NU {
            for c in 0..NU {
                let v = m[0] * self.b_t[r][c];
                hess[(st.thrust + c) * nz + 6 + r] += v;
                hess[(6 + r) * nz + st.thrust + c] += v;
            }
        }
        Ok(())
    }

    fn add_dynamics_hessian(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        m: &[f64],
        hess: &mut [f64],
    ) -> Result<bool, EvalError> {
        let (zeta, f) = self.interval_input(k, x, u);
        let lambda: [f64; NX] = m[..NX].try_into().expect("12 multipliers");
        let fm = self.model_thrust(&f);
        let (_, h) =
            self.cache
                .jacobian_hessian(&self.model, &zeta, &fm, &lambda, self.interval_steps(k));
        self.add_interval_hessian(k, &h, hess);
        Ok(true)
    }
}
