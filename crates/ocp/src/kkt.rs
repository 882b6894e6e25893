//! An independent check of the first-order optimality (KKT) conditions of a returned point.
//!
//! It uses nothing of the solver: only the problem's functions and the point, with the
//! Lagrangian
//! `L = Σ l_k + Σ π_{k+1}ᵀ (F_k(z_k) − x_{k+1}) + π_0ᵀ (x̂ − x_0) + Σ y_kᵀ g_k + Σ ν_kᵀ z_k`,
//! where a positive bound multiplier ν or path multiplier y means "upper side active" and a
//! negative one "lower side active".

use crate::problem::{EvalError, OcpProblem};
use serde::Serialize;

/// A primal–dual point, per stage, in the problem's own units.
#[derive(Clone, Debug, Default)]
pub struct KktPoint {
    /// States x_k, k = 0..=N.
    pub x: Vec<Vec<f64>>,
    /// Inputs u_k, k = 0..=N (empty at N).
    pub u: Vec<Vec<f64>>,
    /// Dynamics multipliers π_k, k = 0..=N (π_0 belongs to x_0 = x̂).
    pub pi: Vec<Vec<f64>>,
    /// Bound multipliers ν_k (length nz_k).
    pub bound: Vec<Vec<f64>>,
    /// Path-constraint multipliers y_k (length ng_k).
    pub path: Vec<Vec<f64>>,
}

/// Residuals of the KKT conditions (∞-norms, unscaled).
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct KktReport {
    /// ‖∇_z L‖∞.
    pub stationarity: f64,
    /// ‖∇_z L‖∞ relative to max(1, ‖∇l‖∞).
    pub stationarity_relative: f64,
    /// Largest violation of dynamics, initial state, bounds and path constraints.
    pub primal: f64,
    /// Largest |multiplier × distance to its active side|, or ∞ for a multiplier whose side
    /// has no bound (a wrong sign).
    pub complementarity: f64,
    /// Objective at the point.
    pub objective: f64,
    /// Where ‖∇_z L‖∞ is reached: (stage k, component of z_k).
    pub stationarity_at: (usize, usize),
}

/// Recompute the KKT residuals of `point` for `problem`.
pub fn check_kkt<P: OcpProblem + ?Sized>(
    problem: &P,
    point: &KktPoint,
) -> Result<KktReport, EvalError> {
    let n = problem.horizon();
    let mut rep = KktReport::default();
    let mut grad_max = 0.0f64;
    let mut x0 = vec![0.0; problem.dims(0).nx];
    problem.initial_state(&mut x0);
    for (a, b) in point.x[0].iter().zip(&x0) {
        rep.primal = rep.primal.max((a - b).abs());
    }
    for k in 0..=n {
        let d = problem.dims(k);
        let nz = d.nx + d.nu;
        let (x, u) = (&point.x[k], &point.u[k]);
        // ∇l_k
        let mut stat = vec![0.0; nz];
        rep.objective += problem.cost(k, x, u, Some(&mut stat))?;
        grad_max = grad_max.max(stat.iter().fold(0.0f64, |m, v| m.max(v.abs())));
        // −π_k on the x-part
        for i in 0..d.nx {
            stat[i] -= point.pi[k][i];
        }
        // dynamics
        if k < n {
            let nxn = problem.dims(k + 1).nx;
            let mut next = vec![0.0; nxn];
            let mut jac = vec![0.0; nxn * nz];
            problem.dynamics(k, x, u, &mut next, Some(&mut jac))?;
            for i in 0..nxn {
                rep.primal = rep.primal.max((next[i] - point.x[k + 1][i]).abs());
            }
            for j in 0..nz {
                let mut s = 0.0;
                for i in 0..nxn {
                    s += jac[j * nxn + i] * point.pi[k + 1][i];
                }
                stat[j] += s;
            }
        }
        // path constraints
        if d.ng > 0 {
            let mut g = vec![0.0; d.ng];
            let mut gj = vec![0.0; d.ng * nz];
            problem.path(k, x, u, &mut g, Some(&mut gj))?;
            let mut lo = vec![f64::NEG_INFINITY; d.ng];
            let mut hi = vec![f64::INFINITY; d.ng];
            problem.path_bounds(k, &mut lo, &mut hi);
            for i in 0..d.ng {
                rep.primal = rep.primal.max(lo[i] - g[i]).max(g[i] - hi[i]);
                let y = point.path[k][i];
                rep.complementarity = rep
                    .complementarity
                    .max(side_complementarity(y, g[i], lo[i], hi[i]));
                for j in 0..nz {
                    stat[j] += gj[j * d.ng + i] * y;
                }
            }
        }
        // bounds
        let mut lo = vec![f64::NEG_INFINITY; nz];
        let mut hi = vec![f64::INFINITY; nz];
        problem.bounds(k, &mut lo, &mut hi);
        for j in 0..nz {
            let z = if j < d.nx { x[j] } else { u[j - d.nx] };
            rep.primal = rep.primal.max(lo[j] - z).max(z - hi[j]);
            let nu = point.bound[k][j];
            rep.complementarity = rep
                .complementarity
                .max(side_complementarity(nu, z, lo[j], hi[j]));
            stat[j] += nu;
        }
        for (j, v) in stat.iter().enumerate() {
            if v.abs() > rep.stationarity {
                rep.stationarity = v.abs();
                rep.stationarity_at = (k, j);
            }
        }
    }
    rep.stationarity_relative = rep.stationarity / grad_max.max(1.0);
    Ok(rep)
}

/// |multiplier| × distance to the side its sign says is active (∞ if that side is unbounded).
fn side_complementarity(mult: f64, value: f64, lo: f64, hi: f64) -> f64 {
    if lo == hi {
        // An equality: its multiplier may have either sign.
        0.0
    } else if mult > 0.0 {
        if hi.is_finite() {
            mult * (hi - value).abs()
        } else {
            f64::INFINITY
        }
    } else if mult < 0.0 {
        if lo.is_finite() {
            -mult * (value - lo).abs()
        } else {
            f64::INFINITY
        }
    } else {
        0.0
    }
}
