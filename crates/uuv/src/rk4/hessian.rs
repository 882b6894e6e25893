//! Exact second derivatives ∇²_{(x,u)} (λᵀ F(x, u)) of the shooting interval.
//!
//! F is 4·substeps evaluations of h glued by linear combinations, so
//! ∇²(λᵀF) = Σ_i J_iᵀ (μ_iᵀ ∇²h(x_i)) J_i over the h-nodes i, with J_i the forward sensitivity
//! of node i's input (the D15 duals of the Jacobian pass) and μ_i the adjoint of node i's
//! output (one backward sweep). h is affine in u and independent of the position, so
//! μᵀ∇²h is a 9×9 matrix in (angles, twist), here from nested duals.

use super::jacobian::{seed, stage, D15, DIRS};
use super::step_with;
use crate::real::build;
use crate::{Dual, Model};
use nalgebra::SMatrix;

type D9 = Dual<f64, 9>;
type D99 = Dual<D9, 9>;

/// Substep start states kept on the stack up to this many substeps (more use the heap).
const STACK_SUBSTEPS: usize = 8;

/// μᵀ∇²h and μᵀ∂h/∂x at the node `z` (both over x[3..12]).
fn node_curvature(
    model: &Model,
    z: &[f64; 12],
    mu: &[f64; 12],
    current: &[f64; 3],
) -> (SMatrix<f64, 9, 9>, [f64; 9]) {
    let zz: [D99; 12] = core::array::from_fn(|i| {
        if i < 3 {
            D99::constant(D9::constant(z[i]))
        } else {
            let mut d = D99::constant(D9::variable(z[i], i - 3));
            d.eps[i - 3] = D9::constant(1.0);
            d
        }
    });
    let y = model.unforced_derivative(&zz, current, 1.0);
    let mut hess = SMatrix::<f64, 9, 9>::zeros();
    let mut grad = [0.0; 9];
    for (k, yk) in y.iter().enumerate() {
        let m = mu[k];
        if m == 0.0 {
            continue;
        }
        for a in 0..9 {
            grad[a] += m * yk.re.eps[a];
            for b in 0..9 {
                hess[(a, b)] += m * yk.eps[a].eps[b];
            }
        }
    }
    (hess, grad)
}

/// ∇²_{(x,u)} (λᵀ F(x, u)), 18×18 in the order (x, u), of `substeps` RK4 steps of
/// dt/substeps (0 counts as 1). The position rows and columns are zero (h ignores position).
pub fn interval_hessian(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    lambda: &[f64; 12],
) -> SMatrix<f64, 18, 18> {
    interval_hessian_in_current(model, x, u, dt, substeps, lambda, &[0.0; 3])
}

/// [`interval_hessian`] in a constant world-frame current (m/s).
pub fn interval_hessian_in_current(
    model: &Model,
    x: &[f64; 12],
    u: &[f64; 6],
    dt: f64,
    substeps: usize,
    lambda: &[f64; 12],
    current: &[f64; 3],
) -> SMatrix<f64, 18, 18> {
    let n = substeps.max(1);
    let h = dt / n as f64;
    let acc = model.thrust_acceleration(u);

    // Forward: the dual state at the start of each substep.
    let mut stack = [[D15::constant(0.0); 12]; STACK_SUBSTEPS];
    let mut heap = Vec::new();
    let starts: &mut [[D15; 12]] = if n <= STACK_SUBSTEPS {
        &mut stack[..n]
    } else {
        heap.resize(n, [D15::constant(0.0); 12]);
        &mut heap
    };
    let mut xk = seed(x);
    for start in starts.iter_mut() {
        *start = xk;
        xk = step_with(
            &xk,
            h,
            #[inline(always)]
            |z| stage(model, z, &acc, current),
        );
    }

    // Backward: adjoints of the stage outputs, curvature of each node.
    let mut hess15 = SMatrix::<f64, DIRS, DIRS>::zeros();
    let mut adj = *lambda;
    for start in starts.iter().rev() {
        let k1 = stage(model, start, &acc, current);
        let x2: [D15; 12] = build(
            #[inline(always)]
            |i| start[i] + k1[i] * (h * 0.5),
        );
        let k2 = stage(model, &x2, &acc, current);
        let x3: [D15; 12] = build(
            #[inline(always)]
            |i| start[i] + k2[i] * (h * 0.5),
        );
        let k3 = stage(model, &x3, &acc, current);
        let x4: [D15; 12] = build(
            #[inline(always)]
            |i| start[i] + k3[i] * h,
        );
        let nodes = [start, &x2, &x3, &x4];
        // ∂x_{s+1}/∂k_j = b_j h, x_j = x_s + c_j h k_{j−1}
        let b = [h / 6.0, h / 3.0, h / 3.0, h / 6.0];
        let c = [0.0, h * 0.5, h * 0.5, h];
        let mut node_adj = [[0.0; 12]; 4]; // adjoint of node j's input x_j
        let mut next_input_adj = [0.0; 12];
        for j in (0..4).rev() {
            let mu: [f64; 12] = core::array::from_fn(|i| {
                b[j] * adj[i] + c.get(j + 1).map_or(0.0, |cj| cj * next_input_adj[i])
            });
            let node = nodes[j];
            let value = node.map(|d| d.re);
            let (curv, grad) = node_curvature(model, &value, &mu, current);
            let sens = SMatrix::<f64, 9, DIRS>::from_fn(|r, col| node[3 + r].eps[col]);
            hess15 += sens.transpose() * (curv * sens);
            let mut xbar = [0.0; 12];
            xbar[3..].copy_from_slice(&grad);
            node_adj[j] = xbar;
            next_input_adj = xbar;
        }
        for i in 0..12 {
            adj[i] += node_adj.iter().map(|a| a[i]).sum::<f64>();
        }
    }

    let mut out = SMatrix::<f64, 18, 18>::zeros();
    out.fixed_view_mut::<DIRS, DIRS>(3, 3).copy_from(&hess15);
    out
}
