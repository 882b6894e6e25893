//! Exact Jacobians of the shooting interval by forward-mode duals through the RK4 stages.
//!
//! h does not depend on the position, so ∂F/∂pos = [I₃; 0] exactly and only the 9 angle and
//! twist columns plus the 6 thrust columns are propagated (15 directions). h is affine in the
//! thrust with the constant slope [0; M⁻¹B_T], which is added to the derivative parts directly.

use super::step_with;
use crate::{Dual, Model};
use nalgebra::SMatrix;

/// Directions: x[3..12] (9) then u (6).
pub(crate) const DIRS: usize = 15;
pub(crate) type D15 = Dual<f64, DIRS>;

/// F(x, u) and its exact Jacobians.
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalJacobian {
    /// F(x, u).
    pub x_next: [f64; 12],
    /// A = ∂F/∂x (12×12).
    pub a: SMatrix<f64, 12, 12>,
    /// B = ∂F/∂u (12×6).
    pub b: SMatrix<f64, 12, 6>,
}

/// The seeded state: x[3..12] are the independent variables 0..9.
pub(crate) fn seed(x: &[f64; 12]) -> [D15; 12] {
    core::array::from_fn(|i| {
        if i < 3 {
            D15::constant(x[i])
        } else {
            D15::variable(x[i], i - 3)
        }
    })
}

/// h(z, u) in duals: unforced part by duals (in the world-frame current `current`), thrust
/// part (value and slope) added exactly.
#[inline(always)]
pub(crate) fn stage(model: &Model, z: &[D15; 12], acc: &[f64; 6], current: &[f64; 3]) -> [D15; 12] {
    let mut d = model.unforced_derivative(z, current, 1.0);
    let slope = model.thrust_acceleration_matrix();
    for r in 0..6 {
        d[6 + r].re += acc[r];
        for (e, s) in d[6 + r].eps[9..].iter_mut().zip(&slope[r]) {
            *e += s;
        }
    }
    d
}

/// F(x, u), A = ∂F/∂x and B = ∂F/∂u of `substeps` RK4 steps of dt/substeps (0 counts as 1).
pub fn interval_jacobian(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
) -> IntervalJacobian {
    interval_jacobian_in_current(model, x, u, dt, substeps, &[0.0; 3])
}

/// [`interval_jacobian`] in a constant world-frame current (m/s).
pub fn interval_jacobian_in_current(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    current: &[f64; 3],
) -> IntervalJacobian {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has the feature the function is compiled for.
        return unsafe { jacobian_avx2(model, x, u, dt, substeps, current) };
    }
    jacobian(model, x, u, dt, substeps, current)
}

/// The same code compiled for 4-wide vectors: the dual parts are arrays of 15.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn jacobian_avx2(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    current: &[f64; 3],
) -> IntervalJacobian {
    jacobian(model, x, u, dt, substeps, current)
}

#[inline(always)]
fn jacobian(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    current: &[f64; 3],
) -> IntervalJacobian {
    let n = substeps.max(1);
    let h = dt / n as f64;
    let acc = model.thrust_acceleration(u);
    let mut xk = seed(x);
    for _ in 0..n {
        xk = step_with(
            &xk,
            h,
            #[inline(always)]
            |z| stage(model, z, &acc, current),
        );
    }
    let mut a = SMatrix::<f64, 12, 12>::zeros();
    let mut b = SMatrix::<f64, 12, 6>::zeros();
    for r in 0..12 {
        for c in 0..9 {
            a[(r, 3 + c)] = xk[r].eps[c];
        }
        for c in 0..6 {
            b[(r, c)] = xk[r].eps[9 + c];
        }
    }
    for k in 0..3 {
        a[(k, k)] = 1.0;
    }
    IntervalJacobian {
        x_next: xk.map(|d| d.re),
        a,
        b,
    }
}
