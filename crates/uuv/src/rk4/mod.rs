//! Classic RK4 (Eq. 17) and the shooting interval F(x, u) of the controller: `substeps` RK4
//! steps of dt/substeps with zero-order-hold thrust, with exact first and second derivatives.

#[doc(hidden)]
pub mod fast;
mod hessian;
mod jacobian;
mod water;

pub use jacobian::IntervalJacobian;

/// ∇²_{(x,u)}(λᵀF) of a shooting interval, 18×18 in the order (x, u).
pub type IntervalHessian = SMatrix<f64, 18, 18>;

use crate::real::build;
use crate::{Model, Real};
use nalgebra::SMatrix;

/// The dual-number implementations for any [`Model`] (plant or controller), the reference the
/// analytic fast path is checked against. The functions of [`crate::rk4`] choose between them.
pub mod generic {
    pub use super::hessian::{interval_hessian, interval_hessian_in_current};
    pub use super::jacobian::{interval_jacobian, interval_jacobian_in_current};

    use super::step_with;
    use crate::Model;

    /// F(x, u): `substeps` RK4 steps of dt/substeps (no current, thrust held); 0 counts as 1.
    pub fn interval(
        model: &Model,
        x: &[f64; 12],
        u: &[f64; 6],
        dt: f64,
        substeps: usize,
    ) -> [f64; 12] {
        interval_in_current(model, x, u, dt, substeps, &[0.0; 3])
    }

    /// [`interval`] in a constant world-frame current (m/s).
    pub fn interval_in_current(
        model: &Model,
        x: &[f64; 12],
        u: &[f64; 6],
        dt: f64,
        substeps: usize,
        current: &[f64; 3],
    ) -> [f64; 12] {
        let n = substeps.max(1);
        let h = dt / n as f64;
        let acc = model.thrust_acceleration(u);
        let mut xk = *x;
        for _ in 0..n {
            xk = step_with(&xk, h, |z| {
                let mut d = model.unforced_derivative(z, current, 1.0);
                for i in 0..6 {
                    d[6 + i] += acc[i];
                }
                d
            });
        }
        xk
    }
}

/// One classic RK4 step of size `h` for ẋ = f(x) (Eq. 17).
#[inline(always)]
pub fn step_with<S: Real, const N: usize>(
    x: &[S; N],
    h: f64,
    mut f: impl FnMut(&[S; N]) -> [S; N],
) -> [S; N] {
    let half = h * 0.5;
    let k1 = f(x);
    let x2 = build(
        #[inline(always)]
        |i| x[i] + k1[i] * half,
    );
    let k2 = f(&x2);
    let x3 = build(
        #[inline(always)]
        |i| x[i] + k2[i] * half,
    );
    let k3 = f(&x3);
    let x4 = build(
        #[inline(always)]
        |i| x[i] + k3[i] * h,
    );
    let k4 = f(&x4);
    let sixth = h / 6.0;
    build(
        #[inline(always)]
        |i| x[i] + (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * sixth,
    )
}

/// One RK4 step of the vehicle model with constant thrust and current.
pub fn step<S: Real>(
    model: &Model,
    x: &[S; 12],
    thrust: &[S; 6],
    current_world: &[f64; 3],
    h: f64,
) -> [S; 12] {
    step_with(x, h, |z| model.state_derivative(z, thrust, current_world))
}

/// F(x, u): `substeps` RK4 steps of dt/substeps (no current, thrust held); 0 substeps count as 1.
///
/// A controllers' model ([`Model::has_analytic_derivatives`]) takes the plain-`f64` fast path,
/// any other [`generic::interval`].
pub fn interval(model: &Model, x: &[f64; 12], u: &[f64; 6], dt: f64, substeps: usize) -> [f64; 12] {
    match model.controller_dynamics() {
        Some(d) => fast::interval(d, x, u, dt, substeps),
        None => generic::interval(model, x, u, dt, substeps),
    }
}

/// F(x, u), A = ∂F/∂x and B = ∂F/∂u of `substeps` RK4 steps of dt/substeps (0 counts as 1),
/// exact: hand-derived sensitivities for a controllers' model, else [`generic::interval_jacobian`].
pub fn interval_jacobian(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
) -> IntervalJacobian {
    match model.controller_dynamics() {
        Some(d) => fast::jacobian(d, x, u, dt, substeps),
        None => generic::interval_jacobian(model, x, u, dt, substeps),
    }
}

/// ∇²_{(x,u)} (λᵀ F(x, u)), 18×18 in the order (x, u), of `substeps` RK4 steps of dt/substeps
/// (0 counts as 1). The position rows and columns are zero (h ignores position). Hand-derived
/// for a controllers' model, else [`generic::interval_hessian`].
pub fn interval_hessian(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    lambda: &[f64; 12],
) -> SMatrix<f64, 18, 18> {
    match model.controller_dynamics() {
        Some(d) => fast::jacobian_hessian(d, x, u, dt, substeps, lambda).1,
        None => generic::interval_hessian(model, x, u, dt, substeps, lambda),
    }
}

/// [`interval_jacobian`] and [`interval_hessian`] at the same (x, u) from one forward pass
/// (for a controllers' model the Hessian costs little more than the Jacobian then).
pub fn interval_jacobian_hessian(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    lambda: &[f64; 12],
) -> (IntervalJacobian, SMatrix<f64, 18, 18>) {
    match model.controller_dynamics() {
        Some(d) => fast::jacobian_hessian(d, x, u, dt, substeps, lambda),
        None => (
            generic::interval_jacobian(model, x, u, dt, substeps),
            generic::interval_hessian(model, x, u, dt, substeps, lambda),
        ),
    }
}

/// [`interval`] in a constant world-frame current (m/s). A controllers' model integrates in
/// the water's frame (the still-water fast path on the twist relative to the water, see
/// `rk4/water.rs`); any other model takes [`generic::interval_in_current`].
pub fn interval_in_current(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    current: &[f64; 3],
) -> [f64; 12] {
    if *current == [0.0; 3] {
        return interval(model, x, u, dt, substeps);
    }
    match model.controller_dynamics() {
        Some(d) => water::interval(d, x, u, dt, substeps, current),
        None => generic::interval_in_current(model, x, u, dt, substeps, current),
    }
}

/// [`interval_jacobian`] in a constant world-frame current (m/s), dispatched as
/// [`interval_in_current`].
pub fn interval_jacobian_in_current(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    current: &[f64; 3],
) -> IntervalJacobian {
    if *current == [0.0; 3] {
        return interval_jacobian(model, x, u, dt, substeps);
    }
    match model.controller_dynamics() {
        Some(d) => water::jacobian(d, x, u, dt, substeps, current),
        None => generic::interval_jacobian_in_current(model, x, u, dt, substeps, current),
    }
}

/// [`interval_hessian`] in a constant world-frame current (m/s), dispatched as
/// [`interval_in_current`].
pub fn interval_hessian_in_current(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    lambda: &[f64; 12],
    current: &[f64; 3],
) -> SMatrix<f64, 18, 18> {
    if *current == [0.0; 3] {
        return interval_hessian(model, x, u, dt, substeps, lambda);
    }
    match model.controller_dynamics() {
        Some(d) => water::jacobian_hessian(d, x, u, dt, substeps, lambda, current).1,
        None => generic::interval_hessian_in_current(model, x, u, dt, substeps, lambda, current),
    }
}

/// [`interval_jacobian_in_current`] and [`interval_hessian_in_current`] at the same (x, u),
/// from one forward pass for a controllers' model.
pub fn interval_jacobian_hessian_in_current(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    lambda: &[f64; 12],
    current: &[f64; 3],
) -> (IntervalJacobian, SMatrix<f64, 18, 18>) {
    if *current == [0.0; 3] {
        return interval_jacobian_hessian(model, x, u, dt, substeps, lambda);
    }
    match model.controller_dynamics() {
        Some(d) => water::jacobian_hessian(d, x, u, dt, substeps, lambda, current),
        None => (
            generic::interval_jacobian_in_current(model, x, u, dt, substeps, current),
            generic::interval_hessian_in_current(model, x, u, dt, substeps, lambda, current),
        ),
    }
}
