//! The filter's process model: the controllers' vehicle model with the disturbances as
//! states, z = (ζ, v_c, b) — the world-frame current v_c (m/s) in the relative velocity of the
//! damping and added-mass terms, and a generalised force bias b (body frame, N and N m) added
//! to τ — each disturbance constant (ż = (h + [0; M⁻¹b], 0, 0)). Its RK4 transition and the
//! exact Jacobian of it (dual numbers along all 21 directions).

use nalgebra::SMatrix;
use uuv::{Dual, Model, Real, NX};

/// Dimension of the augmented state: ζ (12), v_c (3), b (6).
pub const NZ: usize = 21;
/// Offset of v_c in z.
pub const CURRENT: usize = NX;
/// Offset of b in z.
pub const BIAS: usize = NX + 3;

/// ∂z⁺/∂z.
pub type Transition = SMatrix<f64, NZ, NZ>;

/// The process model: the vehicle model and M⁻¹ for the bias.
#[derive(Clone, Debug)]
pub struct ProcessModel {
    model: Model,
    mass_inverse: [[f64; 6]; 6],
}

impl ProcessModel {
    /// The process model of a controllers' vehicle model.
    pub fn new(model: Model) -> Self {
        let m = model.mass_inverse();
        ProcessModel {
            mass_inverse: core::array::from_fn(|r| core::array::from_fn(|c| m[(r, c)])),
            model,
        }
    }

    /// The vehicle model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// ż at z with the thrust f_T held.
    pub fn rates<S: Real>(&self, z: &[S; NZ], thrust: &[f64; 6]) -> [S; NZ] {
        let zeta: [S; NX] = core::array::from_fn(|i| z[i]);
        let current = [z[CURRENT], z[CURRENT + 1], z[CURRENT + 2]];
        let f = thrust.map(S::from_f64);
        let h = self
            .model
            .state_derivative_in_variable_current(&zeta, &f, &current);
        let mut out = [S::zero(); NZ];
        out[..NX].copy_from_slice(&h);
        for (r, row) in self.mass_inverse.iter().enumerate() {
            for (c, &m) in row.iter().enumerate() {
                if m != 0.0 {
                    out[6 + r] += z[BIAS + c] * m;
                }
            }
        }
        out
    }

    /// ∂ż/∂z at z with the thrust held (the continuous-time linearisation).
    pub fn rates_jacobian(&self, z: &[f64; NZ], thrust: &[f64; 6]) -> Transition {
        let seeded: [Dual<f64, NZ>; NZ] = core::array::from_fn(|i| Dual::variable(z[i], i));
        let out = self.rates(&seeded, thrust);
        Transition::from_fn(|r, c| out[r].eps[c])
    }

    /// z after `dt` (s) with the thrust held: `substeps` RK4 steps.
    pub fn transition(
        &self,
        z: &[f64; NZ],
        thrust: &[f64; 6],
        dt: f64,
        substeps: usize,
    ) -> [f64; NZ] {
        self.integrate(*z, thrust, dt, substeps)
    }

    /// [`ProcessModel::transition`] and its Jacobian ∂z⁺/∂z.
    pub fn transition_jacobian(
        &self,
        z: &[f64; NZ],
        thrust: &[f64; 6],
        dt: f64,
        substeps: usize,
    ) -> ([f64; NZ], Transition) {
        let seeded: [Dual<f64, NZ>; NZ] = core::array::from_fn(|i| Dual::variable(z[i], i));
        let out = self.integrate(seeded, thrust, dt, substeps);
        let value = out.map(|d| d.re);
        let jac = Transition::from_fn(|r, c| out[r].eps[c]);
        (value, jac)
    }

    /// `substeps` RK4 steps of dt/substeps from z, in any scalar.
    fn integrate<S: Real>(
        &self,
        z: [S; NZ],
        thrust: &[f64; 6],
        dt: f64,
        substeps: usize,
    ) -> [S; NZ] {
        let h = dt / substeps as f64;
        (0..substeps).fold(z, |x, _| {
            uuv::rk4::step_with(&x, h, |y| self.rates(y, thrust))
        })
    }
}
