//! The Newton step of a multi-stage problem by a Riccati recursion over the stages.
//!
//! Solves the equality-constrained QP that every interior-point iteration reduces to
//! (inequalities already condensed into the stage Hessians and gradients):
//!
//! ```text
//! min  Σ_k ½ Δz_kᵀ (W_k + δ I) Δz_k + g_kᵀ Δz_k
//! s.t. Δx_0 = d_0,   Δx_{k+1} = [A_k B_k] Δz_k + c_k
//! ```
//! and returns Δz together with the new dynamics multipliers π_k (not increments), at a
//! cost O(Σ_k (nx_k + nu_k)³) instead of a general sparse factorisation. The reduced
//! Hessian is positive definite exactly when every R̃_k = R_k + B_kᵀ P_{k+1} B_k is, so a
//! failed Cholesky factorisation of some R̃_k is the inertia test.

use crate::dense::{
    dot, gemm_nn_acc, gemv_n, gemv_t, potrf, symmetrize_from_lower, syrk_tn_sub_lower, transpose,
    trsv_lower, trsv_lower_t,
};
use crate::layout::Layout;

/// Offsets of the per-stage matrices in the flat storage.
#[derive(Clone, Debug)]
pub(crate) struct BlockOffsets {
    /// W_k: nz_k × nz_k.
    pub hess: Vec<usize>,
    /// [A_k B_k]: nx_{k+1} × nz_k (k < N).
    pub jac: Vec<usize>,
    /// P_k: nx_k × nx_k.
    pub p: Vec<usize>,
    /// L_k: nu_k × nu_k.
    pub l: Vec<usize>,
    /// Y_k: nu_k × nx_k.
    pub y: Vec<usize>,
    /// Path-constraint Jacobians G_k: ng_k × nz_k.
    pub gjac: Vec<usize>,
}

impl BlockOffsets {
    pub fn new(layout: &Layout) -> (Self, [usize; 6]) {
        let n = layout.horizon();
        let mut o = BlockOffsets {
            hess: Vec::with_capacity(n + 2),
            jac: Vec::with_capacity(n + 2),
            p: Vec::with_capacity(n + 2),
            l: Vec::with_capacity(n + 2),
            y: Vec::with_capacity(n + 2),
            gjac: Vec::with_capacity(n + 2),
        };
        let mut tot = [0usize; 6];
        for k in 0..=n {
            let d = layout.dims[k];
            let nx_next = if k < n { layout.dims[k + 1].nx } else { 0 };
            let sizes = [
                d.nz() * d.nz(),
                nx_next * d.nz(),
                d.nx * d.nx,
                d.nu * d.nu,
                d.nu * d.nx,
                d.ng * d.nz(),
            ];
            let vecs = [
                &mut o.hess,
                &mut o.jac,
                &mut o.p,
                &mut o.l,
                &mut o.y,
                &mut o.gjac,
            ];
            for ((v, t), s) in vecs.into_iter().zip(tot.iter_mut()).zip(sizes) {
                v.push(*t);
                *t += s;
            }
        }
        let vecs = [
            &mut o.hess,
            &mut o.jac,
            &mut o.p,
            &mut o.l,
            &mut o.y,
            &mut o.gjac,
        ];
        for (v, t) in vecs.into_iter().zip(tot) {
            v.push(t);
        }
        (o, tot)
    }
}

/// Workspace of the recursion, sized once for a layout.
#[derive(Clone, Debug)]
pub struct Riccati {
    pub(crate) off: BlockOffsets,
    /// Stage Hessians W_k (input).
    pub(crate) hess: Vec<f64>,
    /// Stage gradients g_k (input), flat over z.
    pub(crate) grad: Vec<f64>,
    /// Dynamics Jacobians [A_k B_k] (input).
    pub(crate) jac: Vec<f64>,
    /// Dynamics residuals c_k = F_k(z_k) − x_{k+1} (input), flat over x, at x_off[k+1].
    pub(crate) resid: Vec<f64>,
    /// Initial-state step d_0 (input).
    pub(crate) d0: Vec<f64>,
    p_mat: Vec<f64>,
    p_vec: Vec<f64>,
    l_mat: Vec<f64>,
    y_mat: Vec<f64>,
    y_vec: Vec<f64>,
    /// Scratch: P_{k+1}[A B] (max nx × max nz).
    scratch_m: Vec<f64>,
    /// Scratch: the stage's (nz × nz) Z block.
    scratch_z: Vec<f64>,
    /// Scratch: [A B]ᵀ.
    scratch_jt: Vec<f64>,
    /// Scratch vectors.
    scratch_t: Vec<f64>,
    scratch_q: Vec<f64>,
    /// The regularisation of the last factorisation.
    delta: f64,
}

/// Whether the CPU has AVX2 and FMA (checked once).
#[cfg(target_arch = "x86_64")]
fn has_avx2_fma() -> bool {
    use std::sync::OnceLock;
    static HAS: OnceLock<bool> = OnceLock::new();
    *HAS.get_or_init(|| is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma"))
}

/// Failure of the factorisation: R̃_k not positive definite at this stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NotPositiveDefinite {
    /// Stage whose R̃_k failed.
    pub stage: usize,
}

impl Riccati {
    /// Workspace for a layout.
    pub fn new(layout: &Layout) -> Self {
        let (off, tot) = BlockOffsets::new(layout);
        let max_nx = layout.dims.iter().map(|d| d.nx).max().unwrap_or(0);
        let max_nz = layout.dims.iter().map(|d| d.nz()).max().unwrap_or(0);
        Riccati {
            hess: vec![0.0; tot[0]],
            grad: vec![0.0; layout.nz_total()],
            jac: vec![0.0; tot[1]],
            resid: vec![0.0; layout.nx_total()],
            d0: vec![0.0; layout.dims[0].nx],
            p_mat: vec![0.0; tot[2]],
            p_vec: vec![0.0; layout.nx_total()],
            l_mat: vec![0.0; tot[3]],
            y_mat: vec![0.0; tot[4]],
            y_vec: vec![0.0; layout.nz_total()],
            scratch_m: vec![0.0; max_nx * max_nz],
            scratch_z: vec![0.0; max_nz * max_nz],
            scratch_jt: vec![0.0; max_nx * max_nz],
            scratch_t: vec![0.0; max_nx.max(max_nz)],
            scratch_q: vec![0.0; max_nz],
            delta: 0.0,
            off,
        }
    }

    /// Stage Hessian block W_k (nz × nz, column-major).
    pub fn hess_mut(&mut self, k: usize) -> &mut [f64] {
        &mut self.hess[self.off.hess[k]..self.off.hess[k + 1]]
    }

    /// Dynamics Jacobian block [A_k B_k].
    pub fn jac_mut(&mut self, k: usize) -> &mut [f64] {
        &mut self.jac[self.off.jac[k]..self.off.jac[k + 1]]
    }

    /// Backward sweep: factorise with diagonal regularisation `delta` added to every W_k,
    /// and run the vector sweep for the stored right-hand side (`grad`, `resid`).
    pub fn factor(&mut self, layout: &Layout, delta: f64) -> Result<(), NotPositiveDefinite> {
        #[cfg(target_arch = "x86_64")]
        if has_avx2_fma() {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { self.factor_avx2(layout, delta) };
        }
        self.factor_generic(layout, delta)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn factor_avx2(
        &mut self,
        layout: &Layout,
        delta: f64,
    ) -> Result<(), NotPositiveDefinite> {
        self.factor_generic(layout, delta)
    }

    #[inline(always)]
    fn factor_generic(&mut self, layout: &Layout, delta: f64) -> Result<(), NotPositiveDefinite> {
        let n = layout.horizon();
        self.delta = delta;
        // Terminal stage: P_N = W_N + δI.
        {
            let nx = layout.dims[n].nx;
            let (ph, pp) = (self.off.hess[n], self.off.p[n]);
            self.p_mat[pp..pp + nx * nx].copy_from_slice(&self.hess[ph..ph + nx * nx]);
            for i in 0..nx {
                self.p_mat[pp + i * nx + i] += delta;
            }
        }
        for k in (0..n).rev() {
            let d = layout.dims[k];
            let (nx, nu, nz) = (d.nx, d.nu, d.nz());
            let nxn = layout.dims[k + 1].nx;
            let jac = &self.jac[self.off.jac[k]..self.off.jac[k + 1]];
            let pn = &self.p_mat[self.off.p[k + 1]..self.off.p[k + 2]];
            // M = P [A B] (skipping the Jacobian's zeros);  Z = W + δI + [A B]ᵀ M, lower
            // triangle only (everything read below lives there).
            let m = &mut self.scratch_m[..nxn * nz];
            m.iter_mut().for_each(|v| *v = 0.0);
            gemm_nn_acc(nxn, nz, nxn, pn, jac, m, false);
            let jt = &mut self.scratch_jt[..nz * nxn];
            transpose(nxn, nz, jac, jt);
            let z = &mut self.scratch_z[..nz * nz];
            z.copy_from_slice(&self.hess[self.off.hess[k]..self.off.hess[k + 1]]);
            gemm_nn_acc(nz, nz, nxn, jt, m, z, true);
            for j in 0..nz {
                z[j * nz + j] += delta;
            }
            // P_k starts as Q̃ (top-left nx × nx of Z).
            let pk = &mut self.p_mat[self.off.p[k]..self.off.p[k + 1]];
            for j in 0..nx {
                pk[j * nx + j..(j + 1) * nx].copy_from_slice(&z[j * nz + j..j * nz + nx]);
            }
            if nu > 0 {
                let l = &mut self.l_mat[self.off.l[k]..self.off.l[k + 1]];
                for j in 0..nu {
                    l[j * nu..(j + 1) * nu]
                        .copy_from_slice(&z[(nx + j) * nz + nx..(nx + j) * nz + nz]);
                }
                potrf(nu, l).map_err(|_| NotPositiveDefinite { stage: k })?;
                // Y = L⁻¹ S̃, S̃ (nu × nx) = rows nx.. of Z's first nx columns.
                let y = &mut self.y_mat[self.off.y[k]..self.off.y[k + 1]];
                for j in 0..nx {
                    let col = &mut y[j * nu..(j + 1) * nu];
                    col.copy_from_slice(&z[j * nz + nx..j * nz + nz]);
                    trsv_lower(nu, l, col);
                }
                syrk_tn_sub_lower(nx, nu, y, pk, &mut self.scratch_jt);
            }
            symmetrize_from_lower(nx, pk);
        }
        self.backward_vectors(layout, None, false, n);
        Ok(())
    }

    /// The vector part of the backward sweep (p_k and L⁻¹r̃_k) for the gradient `grad`
    /// (the stored one if None) and the stored residuals (or zero ones), from stage `last`
    /// down to 0 (stages after `last` must have a zero gradient when residuals are zero).
    fn backward_vectors(
        &mut self,
        layout: &Layout,
        grad: Option<&[f64]>,
        zero_resid: bool,
        last: usize,
    ) {
        #[cfg(target_arch = "x86_64")]
        if has_avx2_fma() {
            // SAFETY: the CPU has the features the function is compiled for.
            return unsafe { self.backward_vectors_avx2(layout, grad, zero_resid, last) };
        }
        self.backward_vectors_generic(layout, grad, zero_resid, last)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn backward_vectors_avx2(
        &mut self,
        layout: &Layout,
        grad: Option<&[f64]>,
        zero_resid: bool,
        last: usize,
    ) {
        self.backward_vectors_generic(layout, grad, zero_resid, last)
    }

    #[inline(always)]
    fn backward_vectors_generic(
        &mut self,
        layout: &Layout,
        grad: Option<&[f64]>,
        zero_resid: bool,
        last: usize,
    ) {
        let n = layout.horizon();
        let grad = match grad {
            Some(g) => g,
            None => &self.grad,
        };
        if last == n {
            let nx = layout.dims[n].nx;
            let (xo, zo) = (layout.x_off[n], layout.z_off[n]);
            self.p_vec[xo..xo + nx].copy_from_slice(&grad[zo..zo + nx]);
        } else {
            let r = layout.x(last + 1);
            self.p_vec[r].iter_mut().for_each(|v| *v = 0.0);
        }
        let first = if last == n { n } else { last + 1 };
        for k in (0..first).rev() {
            let d = layout.dims[k];
            let (nx, nu, nz) = (d.nx, d.nu, d.nz());
            let nxn = layout.dims[k + 1].nx;
            let jac = &self.jac[self.off.jac[k]..self.off.jac[k + 1]];
            let pn = &self.p_mat[self.off.p[k + 1]..self.off.p[k + 2]];
            let (pv_head, pv_tail) = self.p_vec.split_at_mut(layout.x_off[k + 1]);
            let pvn = &pv_tail[..nxn];
            // t = P c + p
            let t = &mut self.scratch_t[..nxn];
            t.copy_from_slice(pvn);
            if !zero_resid {
                let c = &self.resid[layout.x_off[k + 1]..layout.x_off[k + 2]];
                gemv_n(nxn, nxn, pn, c, 1.0, t);
            }
            // q = g + [A B]ᵀ t
            let q = &mut self.scratch_q[..nz];
            q.copy_from_slice(&grad[layout.z_off[k]..layout.z_off[k + 1]]);
            gemv_t(nxn, nz, jac, t, 1.0, q);
            let pvk = &mut pv_head[layout.x_off[k]..layout.x_off[k] + nx];
            pvk.copy_from_slice(&q[..nx]);
            if nu > 0 {
                let l = &self.l_mat[self.off.l[k]..self.off.l[k + 1]];
                let y = &self.y_mat[self.off.y[k]..self.off.y[k + 1]];
                let yv = &mut self.y_vec[layout.z_off[k]..layout.z_off[k] + nu];
                yv.copy_from_slice(&q[nx..nz]);
                trsv_lower(nu, l, yv);
                for (i, pv) in pvk.iter_mut().enumerate() {
                    *pv -= dot(&y[i * nu..(i + 1) * nu], yv);
                }
            }
        }
    }

    /// Residual of the system the last factorisation solves, at a candidate solution (Δz, π),
    /// written into (`r_stat` over z, `r_dyn` over x with the x_0 part at the x_0 slots): the
    /// stationarity (W + δI) Δz + g + Jᵀπ_{k+1} − π_k, the dynamics J Δz_k + c_k − Δx_{k+1}
    /// and the initial state d_0 − Δx_0. Extra stationarity terms (equality rows) are the
    /// caller's.
    pub fn residual(
        &self,
        layout: &Layout,
        dz: &[f64],
        pi: &[f64],
        r_stat: &mut [f64],
        r_dyn: &mut [f64],
    ) {
        let n = layout.horizon();
        for k in 0..=n {
            let d = layout.dims[k];
            let (nx, nz) = (d.nx, d.nz());
            let rz = layout.z(k);
            let h = &self.hess[self.off.hess[k]..self.off.hess[k + 1]];
            let out = &mut r_stat[rz.clone()];
            out.copy_from_slice(&self.grad[rz.clone()]);
            gemv_n(nz, nz, h, &dz[rz.clone()], 1.0, out);
            for (o, v) in out.iter_mut().zip(&dz[rz.clone()]) {
                *o += self.delta * v;
            }
            for i in 0..nx {
                out[i] -= pi[layout.x_off[k] + i];
            }
            if k < n {
                let nxn = layout.dims[k + 1].nx;
                let jac = &self.jac[self.off.jac[k]..self.off.jac[k + 1]];
                gemv_t(nxn, nz, jac, &pi[layout.x(k + 1)], 1.0, out);
                let rd = &mut r_dyn[layout.x(k + 1)];
                rd.copy_from_slice(&self.resid[layout.x(k + 1)]);
                gemv_n(nxn, nz, jac, &dz[rz], 1.0, rd);
                for (o, v) in rd.iter_mut().zip(&dz[layout.zx(k + 1)]) {
                    *o -= v;
                }
            }
        }
        for i in 0..layout.dims[0].nx {
            r_dyn[i] = self.d0[i] - dz[layout.z_off[0] + i];
        }
    }

    /// Solve again with the factorisation of the last [`factor`](Self::factor) for the stored
    /// right-hand side after it changed (`grad`, `resid`, `d0`).
    pub fn resolve(&mut self, layout: &Layout, dz: &mut [f64], pi: &mut [f64]) {
        self.backward_vectors(layout, None, false, layout.horizon());
        self.forward(layout, false, dz, pi);
    }

    /// Solve again with the factorisation of the last [`factor`](Self::factor) for another
    /// gradient `grad` (non-zero only at stages ≤ `last`), zero dynamics residuals and a zero
    /// initial step: the response of the Newton step to a force on the gradient.
    pub fn solve_response(
        &mut self,
        layout: &Layout,
        grad: &[f64],
        last: usize,
        dz: &mut [f64],
        pi: &mut [f64],
    ) {
        self.backward_vectors(layout, Some(grad), true, last);
        self.forward(layout, true, dz, pi);
    }

    /// Forward sweep after [`factor`](Self::factor): writes Δz (flat over z) and the new
    /// multipliers π (flat over x).
    pub fn solve(&mut self, layout: &Layout, dz: &mut [f64], pi: &mut [f64]) {
        self.forward(layout, false, dz, pi);
    }

    fn forward(&mut self, layout: &Layout, zero_rhs: bool, dz: &mut [f64], pi: &mut [f64]) {
        let n = layout.horizon();
        let nx0 = layout.dims[0].nx;
        if zero_rhs {
            dz[layout.z_off[0]..layout.z_off[0] + nx0]
                .iter_mut()
                .for_each(|v| *v = 0.0);
        } else {
            dz[layout.z_off[0]..layout.z_off[0] + nx0].copy_from_slice(&self.d0);
        }
        for k in 0..=n {
            let d = layout.dims[k];
            let (nx, nu, nz) = (d.nx, d.nu, d.nz());
            let zo = layout.z_off[k];
            // Δu = −L⁻ᵀ (Y Δx + yv)
            if nu > 0 {
                let y = &self.y_mat[self.off.y[k]..self.off.y[k + 1]];
                let l = &self.l_mat[self.off.l[k]..self.off.l[k + 1]];
                let (zx, zu) = dz[zo..zo + nz].split_at_mut(nx);
                zu.copy_from_slice(&self.y_vec[zo..zo + nu]);
                gemv_n(nu, nx, y, zx, 1.0, zu);
                trsv_lower_t(nu, l, zu);
                zu.iter_mut().for_each(|v| *v = -*v);
            }
            // π_k = P_k Δx_k + p_k
            let pk = &self.p_mat[self.off.p[k]..self.off.p[k + 1]];
            let pik = &mut pi[layout.x_off[k]..layout.x_off[k + 1]];
            pik.copy_from_slice(&self.p_vec[layout.x_off[k]..layout.x_off[k + 1]]);
            gemv_n(nx, nx, pk, &dz[zo..zo + nx], 1.0, pik);
            if k < n {
                // Δx_{k+1} = [A B] Δz_k + c_k
                let nxn = layout.dims[k + 1].nx;
                let jac = &self.jac[self.off.jac[k]..self.off.jac[k + 1]];
                let zn = layout.z_off[k + 1];
                let (head, tail) = dz.split_at_mut(zn);
                let xn = &mut tail[..nxn];
                if zero_rhs {
                    xn.iter_mut().for_each(|v| *v = 0.0);
                } else {
                    xn.copy_from_slice(&self.resid[layout.x_off[k + 1]..layout.x_off[k + 2]]);
                }
                gemv_n(nxn, nz, jac, &head[zo..zo + nz], 1.0, xn);
            }
        }
    }
}
