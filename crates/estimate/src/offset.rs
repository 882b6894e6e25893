//! The disturbance as the controllers' model sees it: a thrust f_d added to the commanded f_T
//! in the prediction, f_d = (M⁻¹B_T)⁻¹ · (h(ζ̂, 0; v̂_c) − h(ζ̂, 0; 0) + M⁻¹b̂)_ν, the
//! acceleration the estimated current and bias add at the estimated state. B_T is square and
//! invertible for the RexROV 2, so any generalised force has one; the model's derivatives in
//! f_T are unchanged (a shift), so the fast analytic path and its memo still apply. The
//! current's share is frozen at ζ̂ over the horizon: exact at a steady state (so a constant
//! disturbance leaves no steady error), first-order while the relative velocity changes.

use nalgebra::Matrix6;
use uuv::{Model, NU, NX};

use crate::ekf::Estimate;
use crate::error::EstimatorError;

/// (M⁻¹B_T)⁻¹ and M⁻¹ of a model.
#[derive(Clone, Debug)]
pub struct EquivalentThrust {
    model: Model,
    inverse_thrust_acceleration: Matrix6<f64>,
    mass_inverse: Matrix6<f64>,
}

impl EquivalentThrust {
    /// For a model whose B_T is invertible.
    pub fn new(model: &Model) -> Result<Self, EstimatorError> {
        let a = model.thrust_acceleration_matrix();
        let a = Matrix6::from_fn(|r, c| a[r][c]);
        let inverse = a
            .try_inverse()
            .filter(|m| m.iter().all(|v| v.is_finite()))
            .ok_or(EstimatorError::SingularAllocation)?;
        Ok(EquivalentThrust {
            model: model.clone(),
            inverse_thrust_acceleration: inverse,
            mass_inverse: model.mass_inverse(),
        })
    }

    /// f_d for an estimate (N per thruster); zero if anything is not finite.
    pub fn of(&self, estimate: &Estimate) -> [f64; NU] {
        let (model, zeta) = (&self.model, &estimate.state);
        let still = model.state_derivative(zeta, &[0.0; NU], &[0.0; 3]);
        let moving = model.state_derivative(zeta, &[0.0; NU], &estimate.current_world);
        self.thrust_for(|i| moving[6 + i] - still[6 + i], estimate)
    }

    /// The bias's share of f_d alone, (M⁻¹B_T)⁻¹ M⁻¹b̂ (N per thruster), for a model that
    /// predicts with the estimated current itself; zero if not finite.
    pub fn of_bias(&self, estimate: &Estimate) -> [f64; NU] {
        self.thrust_for(|_| 0.0, estimate)
    }

    /// The thrust that keeps the model at `target` (its twist held, ν̇ = 0) in the estimated
    /// sea: f_s = −(M⁻¹B_T)⁻¹ (h(ζ_d, 0; v̂_c) + M⁻¹b̂)_ν — the steady input of offset-free
    /// MPC's target calculation (Pannocchia & Bemporad), zero if not finite.
    pub fn holding(&self, estimate: &Estimate, target: &[f64; NX]) -> [f64; NU] {
        let h = self
            .model
            .state_derivative(target, &[0.0; NU], &estimate.current_world);
        self.thrust_for(|i| h[6 + i], estimate).map(|f| -f)
    }

    /// (M⁻¹B_T)⁻¹ (a + M⁻¹b̂) for the acceleration a(i), zero if not finite.
    fn thrust_for(&self, acceleration: impl Fn(usize) -> f64, estimate: &Estimate) -> [f64; NU] {
        let bias_acc = self.mass_inverse * nalgebra::Vector6::from(estimate.bias);
        let acc = nalgebra::Vector6::from_fn(|i, _| acceleration(i) + bias_acc[i]);
        let f: [f64; NU] = (self.inverse_thrust_acceleration * acc).into();
        if f.iter().all(|v| v.is_finite()) {
            f
        } else {
            [0.0; NU]
        }
    }
}
