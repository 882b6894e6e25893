//! Offset-free estimation needs the disturbances to be told apart from the state: with the
//! whole state measured (C = I, C_d = 0), Pannocchia & Bemporad's condition
//! rank [I − A, −B_d; C, C_d] = n_x + n_d reduces to rank B_d = n_d, B_d = ∂ζ⁺/∂d. It is
//! checked at construction on the continuous-time B_d = ∂ζ̇/∂d at rest in still water (for a
//! small period the discrete B_d ≈ Δt·B_d has the same rank).

use nalgebra::DMatrix;

use crate::augmented::{ProcessModel, NZ};
use uuv::NX;

/// The rank of ∂ζ̇/∂d over the active disturbance directions `active` (indices into z) and
/// the ratio of its smallest to its largest singular value.
pub fn disturbance_rank(process: &ProcessModel, active: &[usize]) -> (usize, f64) {
    if active.is_empty() {
        return (0, 1.0);
    }
    let jac = process.rates_jacobian(&[0.0; NZ], &[0.0; 6]);
    let bd = DMatrix::from_fn(NX, active.len(), |r, c| jac[(r, active[c])]);
    let sv = bd.singular_values();
    let max = sv.max();
    let min = sv.min();
    let tol = max * 1e-8;
    let rank = sv.iter().filter(|&&s| s > tol).count();
    (rank, if max > 0.0 { min / max } else { 0.0 })
}
