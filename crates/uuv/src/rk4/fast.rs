//! The shooting interval of the controllers' model in plain `f64` with hand-derived
//! derivatives (the fast path; [`super::generic`] is the dual-number reference).
//!
//! Forward: each RK4 node gives k_i = h(x_i) and dK_i = A_c(x_i) X_i + [0 | B_c], with
//! X_i = ∂x_i/∂w the node input's sensitivity to w = (x[3..12], u); only those 15 columns are
//! propagated, since ∂F/∂position = [I₃; 0]. A row of a sensitivity is 16 lanes (15 and a zero
//! pad) so that it is four 4-wide vectors.
//!
//! Second order: F is the 4·substeps nodes glued by linear maps, so
//! ∇²(λᵀF) = Σ_i X̃_iᵀ (μ_iᵀ ∇²h(x_i)) X̃_i, with X̃_i the angle and twist rows of X_i and
//! μ_i the adjoint of node i's output (one backward sweep over the stored nodes).

use super::jacobian::IntervalJacobian;
use super::step_with;
use crate::controller::{curvature, rates, ControllerDynamics, Node};
use nalgebra::SMatrix;

/// One sensitivity row: ∂/∂x[3..12] in lanes 0..9, ∂/∂u in lanes 9..15, lane 15 zero.
type Lanes = [f64; 16];
/// ∂(state)/∂w.
type Sensitivity = [Lanes; 12];
/// ∂(angles, twist)/∂w of a node input: rows 3..12 of its state sensitivity.
type InputSensitivity = [Lanes; 9];

/// Substeps whose nodes one Hessian pass keeps (more are swept in blocks of this many).
const BLOCK: usize = 4;
const ZERO: Lanes = [0.0; 16];

/// ∂x/∂w at the start: x[3..12] are the directions 0..9.
fn seed() -> Sensitivity {
    let mut s = [ZERO; 12];
    for c in 0..9 {
        s[3 + c][c] = 1.0;
    }
    s
}

/// Rows of [0 | B_c]: M⁻¹B_T in lanes 9..15 of the twist rows.
fn thrust_lanes(d: &ControllerDynamics) -> [Lanes; 6] {
    let mut t = [ZERO; 6];
    for (row, b) in t.iter_mut().zip(&d.thrust_acceleration) {
        row[9..15].copy_from_slice(b);
    }
    t
}

/// dK = A_c X + [0 | B_c] for a node, using A_c's zero blocks.
#[inline(always)]
fn node_sensitivity(node: &Node, x: &InputSensitivity, thrust: &[Lanes; 6], out: &mut Sensitivity) {
    let pa = &node.position_angle;
    let r = &node.pose.rotation;
    for i in 0..3 {
        let (p, ri) = (&pa[i], &r[i]);
        for k in 0..16 {
            out[i][k] = p[0] * x[0][k]
                + p[1] * x[1][k]
                + p[2] * x[2][k]
                + ri[0] * x[3][k]
                + ri[1] * x[4][k]
                + ri[2] * x[5][k];
        }
    }
    let ea = &node.euler_angle;
    let t = &node.euler_rate;
    for k in 0..16 {
        out[3][k] = ea[0][0] * x[0][k]
            + ea[0][1] * x[1][k]
            + x[6][k]
            + t[0][1] * x[7][k]
            + t[0][2] * x[8][k];
        out[4][k] = ea[1][0] * x[0][k] + t[1][1] * x[7][k] + t[1][2] * x[8][k];
        out[5][k] = ea[2][0] * x[0][k] + ea[2][1] * x[1][k] + t[2][1] * x[7][k] + t[2][2] * x[8][k];
    }
    for i in 0..6 {
        let (ta, tt, b) = (&node.twist_angle[i], &node.twist_twist[i], &thrust[i]);
        for k in 0..16 {
            out[6 + i][k] = b[k]
                + ta[0] * x[0][k]
                + ta[1] * x[1][k]
                + tt[0] * x[3][k]
                + tt[1] * x[4][k]
                + tt[2] * x[5][k]
                + tt[3] * x[6][k]
                + tt[4] * x[7][k]
                + tt[5] * x[8][k];
        }
    }
}

/// The next node's input sensitivity, S[3..12] + c dK[3..12].
#[inline(always)]
fn next_input(s: &Sensitivity, dk: &Sensitivity, c: f64, out: &mut InputSensitivity) {
    for r in 0..9 {
        for k in 0..16 {
            out[r][k] = s[3 + r][k] + dk[3 + r][k] * c;
        }
    }
}

/// Storage of one RK4 step's four nodes: h and A_c, the input sensitivities X_j, and dK_j.
/// Filled in place (a node is 1 KB, a sensitivity 1.5 KB): no copies, no zeroing per node.
struct Nodes {
    node: [Node; 4],
    input: [InputSensitivity; 4],
    dk: [Sensitivity; 4],
}

impl Nodes {
    fn new() -> Self {
        Nodes {
            node: [Node::default(); 4],
            input: [[ZERO; 9]; 4],
            dk: [[ZERO; 12]; 4],
        }
    }
}

/// One RK4 step of size h of the state and its sensitivity (Eq. 17), its nodes left in `w`.
#[inline(always)]
fn substep(
    d: &ControllerDynamics,
    acc: &[f64; 6],
    thrust: &[Lanes; 6],
    h: f64,
    x: &mut [f64; 12],
    s: &mut Sensitivity,
    w: &mut Nodes,
) {
    let half = h * 0.5;
    // node j + 1 starts at x + c k_j, X + c dK_j
    let ahead = [half, half, h];
    w.input[0].copy_from_slice(&s[3..]);
    let mut z = *x;
    for j in 0..4 {
        w.node[j].set(d, &z, acc);
        node_sensitivity(&w.node[j], &w.input[j], thrust, &mut w.dk[j]);
        if j < 3 {
            next_input(s, &w.dk[j], ahead[j], &mut w.input[j + 1]);
            let rate = &w.node[j].rate;
            for i in 0..12 {
                z[i] = x[i] + rate[i] * ahead[j];
            }
        }
    }
    // the value exactly as `step_with` forms it, so that F is the value path's bit for bit
    let sixth = h / 6.0;
    let [n1, n2, n3, n4] = &w.node;
    for i in 0..12 {
        x[i] += (n1.rate[i] + n2.rate[i] * 2.0 + n3.rate[i] * 2.0 + n4.rate[i]) * sixth;
    }
    let [k1, k2, k3, k4] = &w.dk;
    for i in 0..12 {
        for k in 0..16 {
            s[i][k] += (k1[i][k] + k2[i][k] * 2.0 + k3[i][k] * 2.0 + k4[i][k]) * sixth;
        }
    }
}

fn assemble(x: &[f64; 12], s: &Sensitivity) -> IntervalJacobian {
    let mut a = SMatrix::<f64, 12, 12>::zeros();
    let mut b = SMatrix::<f64, 12, 6>::zeros();
    for r in 0..12 {
        for c in 0..9 {
            a[(r, 3 + c)] = s[r][c];
        }
        for c in 0..6 {
            b[(r, c)] = s[r][9 + c];
        }
    }
    for k in 0..3 {
        a[(k, k)] = 1.0;
    }
    IntervalJacobian { x_next: *x, a, b }
}

/// hess += X̃ᵀ H X̃ over the 15 directions (the upper triangle, by 4-lane blocks).
#[inline(always)]
fn contract(hess: &mut [Lanes; 15], x: &InputSensitivity, h: &[[f64; 9]; 9], y: &mut [Lanes; 9]) {
    for i in 0..9 {
        let hi = &h[i];
        for k in 0..16 {
            y[i][k] = hi[0] * x[0][k]
                + hi[1] * x[1][k]
                + hi[2] * x[2][k]
                + hi[3] * x[3][k]
                + hi[4] * x[4][k]
                + hi[5] * x[5][k]
                + hi[6] * x[6][k]
                + hi[7] * x[7][k]
                + hi[8] * x[8][k];
        }
    }
    for (c, row) in hess.iter_mut().enumerate() {
        let xc: [f64; 9] = core::array::from_fn(|i| x[i][c]);
        // lanes below the diagonal's 4-lane block are not needed (mirrored at the end)
        for k in (c / 4) * 4..16 {
            row[k] += xc[0] * y[0][k]
                + xc[1] * y[1][k]
                + xc[2] * y[2][k]
                + xc[3] * y[3][k]
                + xc[4] * y[4][k]
                + xc[5] * y[5][k]
                + xc[6] * y[6][k]
                + xc[7] * y[7][k]
                + xc[8] * y[8][k];
        }
    }
}

#[inline(always)]
fn interval_body(
    d: &ControllerDynamics,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
) -> [f64; 12] {
    let n = n.max(1);
    let h = dt / n as f64;
    let acc = d.thrust_acceleration(u);
    let mut xk = *x;
    for _ in 0..n {
        xk = step_with(
            &xk,
            h,
            #[inline(always)]
            |z| rates(d, z, &acc),
        );
    }
    xk
}

#[inline(always)]
fn jacobian_body(
    d: &ControllerDynamics,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
) -> IntervalJacobian {
    let n = n.max(1);
    let h = dt / n as f64;
    let acc = d.thrust_acceleration(u);
    let thrust = thrust_lanes(d);
    let mut xk = *x;
    let mut s = seed();
    let mut w = Nodes::new();
    for _ in 0..n {
        substep(d, &acc, &thrust, h, &mut xk, &mut s, &mut w);
    }
    assemble(&xk, &s)
}

/// Kept nodes of up to `BLOCK` RK4 steps for the backward sweep.
struct Tape {
    steps: [Nodes; BLOCK],
    y: [Lanes; 9],
}

#[inline(always)]
fn jacobian_hessian_body(
    d: &ControllerDynamics,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
    lambda: &[f64; 12],
) -> (IntervalJacobian, SMatrix<f64, 18, 18>) {
    let n = n.max(1);
    let h = dt / n as f64;
    let acc = d.thrust_acceleration(u);
    let thrust = thrust_lanes(d);
    // ∂x_{s+1}/∂k_j = b_j, x_j = x_s + c_j k_{j−1}
    let b = [h / 6.0, h / 3.0, h / 3.0, h / 6.0];
    let c = [0.0, h * 0.5, h * 0.5, h];
    let mut tape = Tape {
        steps: [Nodes::new(), Nodes::new(), Nodes::new(), Nodes::new()],
        y: [ZERO; 9],
    };
    let mut hess = [ZERO; 15];
    let mut adj = *lambda;
    let mut jacobian = None;
    let blocks = n.div_ceil(BLOCK);
    for block in (0..blocks).rev() {
        let first = block * BLOCK;
        let count = BLOCK.min(n - first);
        // forward to the block (recomputed: only one block is kept), then through it
        let mut xk = *x;
        let mut s = seed();
        for _ in 0..first {
            substep(d, &acc, &thrust, h, &mut xk, &mut s, &mut tape.steps[0]);
        }
        for step in tape.steps[..count].iter_mut() {
            substep(d, &acc, &thrust, h, &mut xk, &mut s, step);
        }
        if jacobian.is_none() {
            jacobian = Some(assemble(&xk, &s));
        }
        // backward through the block
        for step in tape.steps[..count].iter().rev() {
            let mut next_input_adj = [0.0; 9];
            let mut sum = [0.0; 9];
            for j in (0..4).rev() {
                let c_next = if j < 3 { c[j + 1] } else { 0.0 };
                let mut mu = [0.0; 12];
                for i in 0..12 {
                    let ahead = if i < 3 { 0.0 } else { next_input_adj[i - 3] };
                    mu[i] = b[j] * adj[i] + c_next * ahead;
                }
                let (grad, curv) = curvature(d, &step.node[j], &mu);
                contract(&mut hess, &step.input[j], &curv, &mut tape.y);
                next_input_adj = grad;
                for i in 0..9 {
                    sum[i] += grad[i];
                }
            }
            for i in 0..9 {
                adj[3 + i] += sum[i];
            }
        }
    }
    let mut out = SMatrix::<f64, 18, 18>::zeros();
    for r in 0..15 {
        for k in r..15 {
            out[(3 + r, 3 + k)] = hess[r][k];
            out[(3 + k, 3 + r)] = hess[r][k];
        }
    }
    let jacobian = jacobian.unwrap_or_else(|| jacobian_body(d, x, u, dt, n));
    (jacobian, out)
}

#[cfg(target_arch = "x86_64")]
fn has_avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
}

/// The same bodies compiled for 4-wide vectors (selected at run time).
#[cfg(target_arch = "x86_64")]
mod avx2 {
    use super::*;

    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn interval(
        d: &ControllerDynamics,
        x: &[f64; 12],
        u: &[f64; 6],
        dt: f64,
        n: usize,
    ) -> [f64; 12] {
        interval_body(d, x, u, dt, n)
    }

    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn jacobian(
        d: &ControllerDynamics,
        x: &[f64; 12],
        u: &[f64; 6],
        dt: f64,
        n: usize,
    ) -> IntervalJacobian {
        jacobian_body(d, x, u, dt, n)
    }

    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn jacobian_hessian(
        d: &ControllerDynamics,
        x: &[f64; 12],
        u: &[f64; 6],
        dt: f64,
        n: usize,
        lambda: &[f64; 12],
    ) -> (IntervalJacobian, SMatrix<f64, 18, 18>) {
        jacobian_hessian_body(d, x, u, dt, n, lambda)
    }
}

/// F(x, u) of `n` RK4 steps of dt/n (0 counts as 1).
pub(crate) fn interval(
    d: &ControllerDynamics,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
) -> [f64; 12] {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() {
        // SAFETY: the CPU has the feature the function is compiled for.
        return unsafe { avx2::interval(d, x, u, dt, n) };
    }
    interval_body(d, x, u, dt, n)
}

/// F(x, u) and its Jacobians.
pub(crate) fn jacobian(
    d: &ControllerDynamics,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
) -> IntervalJacobian {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() {
        // SAFETY: the CPU has the feature the function is compiled for.
        return unsafe { avx2::jacobian(d, x, u, dt, n) };
    }
    jacobian_body(d, x, u, dt, n)
}

/// F(x, u), its Jacobians and ∇²(λᵀF) from one forward pass.
pub(crate) fn jacobian_hessian(
    d: &ControllerDynamics,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    n: usize,
    lambda: &[f64; 12],
) -> (IntervalJacobian, SMatrix<f64, 18, 18>) {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() {
        // SAFETY: the CPU has the feature the function is compiled for.
        return unsafe { avx2::jacobian_hessian(d, x, u, dt, n, lambda) };
    }
    jacobian_hessian_body(d, x, u, dt, n, lambda)
}
