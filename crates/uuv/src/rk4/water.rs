//! The controllers' shooting interval in a constant world-frame current, integrated in the
//! water's frame: the fast path's still-water RK4 on the twist relative to the water.
//!
//! With M_RB = blockdiag(m I₃, I_G) and C_RB(ν)ν = [m ω × v; −(I_G ω) × ω] (the controllers'
//! model, [`crate::fast_model`]), an irrotational constant current v_c gives
//! M_RB ν̇ + C_RB(ν)ν = M_RB ν̇_r + C_RB(ν_r)ν_r for ν_r = ν − [v_c^b; 0], v_c^b = R_Iᵇ v_c
//! (d/dt v_c^b = −ω × v_c^b; Fossen 2011, Property 8.1), and M_A, C_A and D already act on
//! ν_r. So ν_r obeys the still-water equations exactly, with the position's rate
//! R_bᴵ v_r + v_c. The interval in the current is then
//!
//! ```text
//! F_c = G ∘ F_0 ∘ T,   T: v ↦ v − w(Θ),   G: (p, v) ↦ (p + v_c dt, v + w(Θ)),   w(Θ) = R(Θ)ᵀ v_c
//! ```
//!
//! with F_0 the still-water interval (RK4 integrates the constant v_c exactly). Its
//! derivatives follow by the chain rule from F_0's hand-derived ones and w's (3 angles, nested
//! duals): A_c = J_G A_0 J_T, B_c = J_G B_0, and with μ = J_Gᵀ λ the adjoint of F_0's output,
//!
//! ```text
//! ∇²(λᵀF_c) = J_Tᵀ [∇²(μᵀF_0) + J_0ᵀ (Σ_i λ_v,i ∇²w_i(Θ')) J_0] J_T − Σ_i (J_0ᵀ μ)_v,i ∇²w_i(Θ)
//! ```
//!
//! (J_0 = [A_0 B_0]; the last two terms live in the angle rows and columns). RK4 in the water's
//! frame is a different discretisation of the same equations than RK4 on ν: the two agree to
//! the method's order (tests/water_frame.rs).

use super::fast;
use super::jacobian::IntervalJacobian;
use crate::fast_model::FastModel;
use crate::kinematics::Attitude;
use crate::{Dual, Real};
use nalgebra::SMatrix;

type D3 = Dual<f64, 3>;
type D33 = Dual<D3, 3>;

/// Where the angles and the linear twist are in the state.
const ANGLES: usize = 3;
const LINEAR: usize = 6;

/// w(Θ) = R(Θ)ᵀ v_c, the current in the body frame, with its first and second derivatives.
struct BodyCurrent {
    /// w_i.
    value: [f64; 3],
    /// ∂w_i/∂Θ_a as `first[i][a]`.
    first: [[f64; 3]; 3],
    /// ∂²w_i/∂Θ_a∂Θ_b as `second[i][a][b]`.
    second: [[[f64; 3]; 3]; 3],
}

impl BodyCurrent {
    fn at(state: &[f64; 12], current: &[f64; 3]) -> BodyCurrent {
        let angles: [D33; 3] = core::array::from_fn(|a| {
            let mut d = D33::constant(D3::variable(state[ANGLES + a], a));
            d.eps[a] = D3::constant(1.0);
            d
        });
        let w = body_current(&angles, current);
        BodyCurrent {
            value: core::array::from_fn(|i| w[i].re.re),
            first: core::array::from_fn(|i| w[i].re.eps),
            second: core::array::from_fn(|i| core::array::from_fn(|a| w[i].eps[a].eps)),
        }
    }

    /// Σ_i weight_i ∇²w_i (3×3).
    fn curvature(&self, weight: &[f64]) -> [[f64; 3]; 3] {
        core::array::from_fn(|a| {
            core::array::from_fn(|b| (0..3).map(|i| weight[i] * self.second[i][a][b]).sum())
        })
    }
}

/// w(Θ) = R(Θ)ᵀ v_c in any scalar: f64 for the value path, nested duals for the derivatives.
fn body_current<S: Real>(angles: &[S; 3], current: &[f64; 3]) -> [S; 3] {
    let rot = Attitude::new(angles).rotation();
    core::array::from_fn(|i| {
        rot[0][i] * current[0] + rot[1][i] * current[1] + rot[2][i] * current[2]
    })
}

/// w at a state's angles, without derivatives.
fn body_current_value(state: &[f64; 12], current: &[f64; 3]) -> [f64; 3] {
    body_current(
        &[state[ANGLES], state[ANGLES + 1], state[ANGLES + 2]],
        current,
    )
}

/// T(x): the twist relative to the water (`w` is w at x).
fn to_water(x: &[f64; 12], w: &[f64; 3]) -> [f64; 12] {
    let mut r = *x;
    for i in 0..3 {
        r[LINEAR + i] -= w[i];
    }
    r
}

/// G(y): back to the twist over ground (`w_end` is w at y), the position carried by the
/// current for `dt`.
fn from_water(y: &[f64; 12], w_end: &[f64; 3], current: &[f64; 3], dt: f64) -> [f64; 12] {
    let mut g = *y;
    for i in 0..3 {
        g[i] += current[i] * dt;
        g[LINEAR + i] += w_end[i];
    }
    g
}

/// F_c(x, u).
pub(crate) fn interval(
    d: &FastModel,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
    current: &[f64; 3],
) -> [f64; 12] {
    // the value path (the line search's) needs no derivatives of w
    let xr = to_water(x, &body_current_value(x, current));
    let y = fast::interval(d, &xr, u, dt, n);
    from_water(&y, &body_current_value(&y, current), current, dt)
}

/// J_G M: the linear twist's rows gain W' × the angle rows (M has `C` columns).
fn left_by_g<const C: usize>(m: &mut SMatrix<f64, 12, C>, w_end: &BodyCurrent) {
    for c in 0..C {
        for i in 0..3 {
            let add: f64 = (0..3).map(|a| w_end.first[i][a] * m[(ANGLES + a, c)]).sum();
            m[(LINEAR + i, c)] += add;
        }
    }
}

/// M J_T: the angle columns lose the linear twist's columns × W (M has `R` rows).
fn right_by_t<const R: usize, const C: usize>(m: &mut SMatrix<f64, R, C>, w: &BodyCurrent) {
    for r in 0..R {
        for a in 0..3 {
            let sub: f64 = (0..3).map(|i| m[(r, LINEAR + i)] * w.first[i][a]).sum();
            m[(r, ANGLES + a)] -= sub;
        }
    }
}

/// F_c and its exact Jacobians.
pub(crate) fn jacobian(
    d: &FastModel,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
    current: &[f64; 3],
) -> IntervalJacobian {
    let w = BodyCurrent::at(x, current);
    let still = fast::jacobian(d, &to_water(x, &w.value), u, dt, n);
    let w_end = BodyCurrent::at(&still.x_next, current);
    chain_jacobian(still, &w, &w_end, current, dt)
}

/// A_c = J_G A_0 J_T, B_c = J_G B_0 (w at the interval's start and end).
fn chain_jacobian(
    still: IntervalJacobian,
    w: &BodyCurrent,
    w_end: &BodyCurrent,
    current: &[f64; 3],
    dt: f64,
) -> IntervalJacobian {
    let x_next = from_water(&still.x_next, &w_end.value, current, dt);
    let (mut a, mut b) = (still.a, still.b);
    right_by_t(&mut a, w);
    left_by_g(&mut a, w_end);
    left_by_g(&mut b, w_end);
    IntervalJacobian { x_next, a, b }
}

/// F_c, its Jacobians and ∇²_{(x,u)}(λᵀF_c) (18×18, order (x, u)).
pub(crate) fn jacobian_hessian(
    d: &FastModel,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
    lambda: &[f64; 12],
    current: &[f64; 3],
) -> (IntervalJacobian, SMatrix<f64, 18, 18>) {
    let w = BodyCurrent::at(x, current);
    let xr = to_water(x, &w.value);
    // μ = J_Gᵀ λ needs w at the end, which needs F_0's value: the value pass is cheap
    // against the Hessian's.
    let w_end = BodyCurrent::at(&fast::interval(d, &xr, u, dt, n), current);
    let mut mu = *lambda;
    for a in 0..3 {
        mu[ANGLES + a] += (0..3)
            .map(|i| w_end.first[i][a] * lambda[LINEAR + i])
            .sum::<f64>();
    }
    let (still, mut hess) = fast::jacobian_hessian(d, &xr, u, dt, n, &mu);
    // J_0ᵀ (Σ_i λ_v,i ∇²w_i(Θ')) J_0: only J_0's angle rows meet it.
    let end_curvature = w_end.curvature(&lambda[LINEAR..LINEAR + 3]);
    let j0_angle_row = |a: usize, c: usize| {
        if c < 12 {
            still.a[(ANGLES + a, c)]
        } else {
            still.b[(ANGLES + a, c - 12)]
        }
    };
    for c in 0..18 {
        let kc: [f64; 3] = core::array::from_fn(|a| {
            (0..3)
                .map(|b| end_curvature[a][b] * j0_angle_row(b, c))
                .sum()
        });
        for r in 0..18 {
            hess[(r, c)] += (0..3).map(|a| j0_angle_row(a, r) * kc[a]).sum::<f64>();
        }
    }
    // J_Tᵀ (·) J_T
    right_by_t(&mut hess, &w);
    let mut ht = hess.transpose();
    right_by_t(&mut ht, &w);
    // − Σ_i (J_0ᵀ μ)_v,i ∇²w_i(Θ): the adjoint of T's output v_r is J_0ᵀ μ's v entries.
    let v_adjoint: [f64; 3] =
        core::array::from_fn(|i| (0..12).map(|r| still.a[(r, LINEAR + i)] * mu[r]).sum());
    let start_curvature = w.curvature(&v_adjoint);
    for a in 0..3 {
        for b in 0..3 {
            ht[(ANGLES + a, ANGLES + b)] -= start_curvature[a][b];
        }
    }
    // exactly symmetric, as the still-water Hessian is
    let hess = (ht + ht.transpose()) * 0.5;
    (chain_jacobian(still, &w, &w_end, current, dt), hess)
}
