//! Central finite-difference checks of every derivative a problem gives the solver.

use crate::problem::{EvalError, OcpProblem};
use serde::Serialize;

/// Largest relative disagreement between exact and finite-difference derivatives of one kind.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct DerivativeReport {
    /// Cost gradients.
    pub cost_gradient: f64,
    /// Cost Hessians (from finite differences of the exact gradient).
    pub cost_hessian: f64,
    /// Dynamics Jacobians.
    pub dynamics_jacobian: f64,
    /// Dynamics second derivatives contracted with the given multipliers (if provided).
    pub dynamics_hessian: f64,
    /// Path-constraint Jacobians.
    pub path_jacobian: f64,
    /// Path-constraint second derivatives contracted with the given multipliers.
    pub path_hessian: f64,
    /// [`OcpProblem::dynamics_with_hessian`] against the separate calls it stands for
    /// (value, Jacobian and Hessian; relative to each block's size).
    pub combined_dynamics: f64,
}

impl DerivativeReport {
    /// The worst of all.
    pub fn worst(&self) -> f64 {
        [
            self.cost_gradient,
            self.cost_hessian,
            self.dynamics_jacobian,
            self.dynamics_hessian,
            self.path_jacobian,
            self.path_hessian,
            self.combined_dynamics,
        ]
        .into_iter()
        .fold(0.0, f64::max)
    }
}

/// |a − b| / max(1, |a|, |b|)... scaled by `scale` (the size of the derivative block).
fn rel(a: f64, b: f64, scale: f64) -> f64 {
    (a - b).abs() / scale.max(1e-12)
}

fn block_scale(v: &[f64]) -> f64 {
    v.iter().fold(1e-300f64, |m, x| m.max(x.abs())).max(1e-8)
}

/// Compare each stage's exact derivatives at `(x[k], u[k])` with central differences of
/// step `h` (relative to each variable's size). Dynamics and path Hessians are checked with
/// the multipliers `pi[k+1]` and `y[k]` (vectors of ones if empty).
pub fn check_derivatives<P: OcpProblem + ?Sized>(
    problem: &P,
    x: &[Vec<f64>],
    u: &[Vec<f64>],
    h: f64,
) -> Result<DerivativeReport, EvalError> {
    let n = problem.horizon();
    let mut rep = DerivativeReport::default();
    for k in 0..=n {
        let d = problem.dims(k);
        let nz = d.nx + d.nu;
        let z0: Vec<f64> = x[k].iter().chain(u[k].iter()).copied().collect();
        let split = |z: &[f64]| (z[..d.nx].to_vec(), z[d.nx..].to_vec());
        let step = |i: usize| h * z0[i].abs().max(1.0);
        // Cost gradient and Hessian.
        let mut grad = vec![0.0; nz];
        problem.cost(k, &x[k], &u[k], Some(&mut grad))?;
        let mut hess = vec![0.0; nz * nz];
        problem.add_cost_hessian(k, &x[k], &u[k], &mut hess)?;
        let gs = block_scale(&grad);
        let hs = block_scale(&hess);
        for i in 0..nz {
            let hi = step(i);
            let mut zp = z0.clone();
            zp[i] += hi;
            let mut zm = z0.clone();
            zm[i] -= hi;
            let (xp, up) = split(&zp);
            let (xm, um) = split(&zm);
            let mut gp = vec![0.0; nz];
            let mut gm = vec![0.0; nz];
            let fp = problem.cost(k, &xp, &up, Some(&mut gp))?;
            let fm = problem.cost(k, &xm, &um, Some(&mut gm))?;
            rep.cost_gradient = rep
                .cost_gradient
                .max(rel((fp - fm) / (2.0 * hi), grad[i], gs));
            for j in 0..nz {
                let fd = (gp[j] - gm[j]) / (2.0 * hi);
                rep.cost_hessian = rep.cost_hessian.max(rel(fd, hess[i * nz + j], hs));
            }
        }
        // Dynamics.
        if k < n {
            let nxn = problem.dims(k + 1).nx;
            let mut f = vec![0.0; nxn];
            let mut jac = vec![0.0; nxn * nz];
            problem.dynamics(k, &x[k], &u[k], &mut f, Some(&mut jac))?;
            let mult = vec![1.0; nxn];
            let mut dh = vec![0.0; nz * nz];
            let has_h = problem.add_dynamics_hessian(k, &x[k], &u[k], &mult, &mut dh)?;
            let js = block_scale(&jac);
            let dhs = block_scale(&dh);
            if has_h {
                // the one-call form with uneven multipliers, against the separate calls
                let mult2: Vec<f64> = (0..nxn).map(|r| 1.0 - 0.37 * r as f64).collect();
                let mut dh_sep = vec![0.0; nz * nz];
                problem.add_dynamics_hessian(k, &x[k], &u[k], &mult2, &mut dh_sep)?;
                let (mut f2, mut jac2) = (vec![0.0; nxn], vec![0.0; nxn * nz]);
                let mut dh2 = vec![0.0; nz * nz];
                problem
                    .dynamics_with_hessian(k, &x[k], &u[k], &mult2, &mut f2, &mut jac2, &mut dh2)?;
                let fs = block_scale(&f);
                let dh_sep_s = block_scale(&dh_sep);
                for (a, b) in f2.iter().zip(&f) {
                    rep.combined_dynamics = rep.combined_dynamics.max(rel(*a, *b, fs));
                }
                for (a, b) in jac2.iter().zip(&jac) {
                    rep.combined_dynamics = rep.combined_dynamics.max(rel(*a, *b, js));
                }
                for (a, b) in dh2.iter().zip(&dh_sep) {
                    rep.combined_dynamics = rep.combined_dynamics.max(rel(*a, *b, dh_sep_s));
                }
            }
            for i in 0..nz {
                let hi = step(i);
                let mut zp = z0.clone();
                zp[i] += hi;
                let mut zm = z0.clone();
                zm[i] -= hi;
                let (xp, up) = split(&zp);
                let (xm, um) = split(&zm);
                let mut fp = vec![0.0; nxn];
                let mut fm = vec![0.0; nxn];
                let mut jp = vec![0.0; nxn * nz];
                let mut jm = vec![0.0; nxn * nz];
                problem.dynamics(k, &xp, &up, &mut fp, Some(&mut jp))?;
                problem.dynamics(k, &xm, &um, &mut fm, Some(&mut jm))?;
                for r in 0..nxn {
                    let fd = (fp[r] - fm[r]) / (2.0 * hi);
                    rep.dynamics_jacobian =
                        rep.dynamics_jacobian.max(rel(fd, jac[i * nxn + r], js));
                }
                if has_h {
                    // column i of Σ m_r ∇²F_r = d/dz_i of (Jᵀ m)
                    for j in 0..nz {
                        let mut fd = 0.0;
                        for r in 0..nxn {
                            fd += mult[r] * (jp[j * nxn + r] - jm[j * nxn + r]) / (2.0 * hi);
                        }
                        rep.dynamics_hessian =
                            rep.dynamics_hessian.max(rel(fd, dh[i * nz + j], dhs));
                    }
                }
            }
        }
        // Path constraints.
        if d.ng > 0 {
            let ng = d.ng;
            let mut g = vec![0.0; ng];
            let mut gj = vec![0.0; ng * nz];
            problem.path(k, &x[k], &u[k], &mut g, Some(&mut gj))?;
            let mult = vec![1.0; ng];
            let mut ph = vec![0.0; nz * nz];
            problem.add_path_hessian(k, &x[k], &u[k], &mult, &mut ph)?;
            let js = block_scale(&gj);
            let phs = block_scale(&ph);
            for i in 0..nz {
                let hi = step(i);
                let mut zp = z0.clone();
                zp[i] += hi;
                let mut zm = z0.clone();
                zm[i] -= hi;
                let (xp, up) = split(&zp);
                let (xm, um) = split(&zm);
                let mut gp = vec![0.0; ng];
                let mut gm = vec![0.0; ng];
                let mut jp = vec![0.0; ng * nz];
                let mut jm = vec![0.0; ng * nz];
                problem.path(k, &xp, &up, &mut gp, Some(&mut jp))?;
                problem.path(k, &xm, &um, &mut gm, Some(&mut jm))?;
                for r in 0..ng {
                    let fd = (gp[r] - gm[r]) / (2.0 * hi);
                    rep.path_jacobian = rep.path_jacobian.max(rel(fd, gj[i * ng + r], js));
                }
                for j in 0..nz {
                    let mut fd = 0.0;
                    for r in 0..ng {
                        fd += mult[r] * (jp[j * ng + r] - jm[j * ng + r]) / (2.0 * hi);
                    }
                    rep.path_hessian = rep.path_hessian.max(rel(fd, ph[i * nz + j], phs));
                }
            }
        }
    }
    Ok(rep)
}
