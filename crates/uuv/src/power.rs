//! Thruster power and energy (Eqs. 30–35).

use crate::VehicleParams;

/// Joules in one watt-hour.
pub const JOULES_PER_WH: f64 = 3600.0;

/// P_j = C_p |f| √(|f| / C_f) (Eq. 34) with C_p = C_τ / C_f.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowerModel {
    /// C_p [W / N^1.5 · √N] = C_τ / C_f.
    pub power_coefficient: f64,
    /// C_f.
    pub thrust_coefficient: f64,
}

impl PowerModel {
    /// From the vehicle's thruster data.
    pub fn from_params(params: &VehicleParams) -> Self {
        PowerModel {
            power_coefficient: params.power_coefficient(),
            thrust_coefficient: params.thrusters.thrust_coefficient,
        }
    }
}

/// Electrical power (W) of the thrusters that hold `model` still and level against its net
/// buoyancy ([`crate::Model::hover_thrust`], Eq. 34): a floor under every mission's power.
pub fn hover_power(model: &crate::Model) -> Option<f64> {
    Some(total_power(model.power(), &model.hover_thrust()?))
}

/// The thrust that holds `model` in a steady, level surge at `speed` m/s through still
/// water, 10 m deep: the f with ν̇(ζ, f) = 0 at ν = (speed, 0, …, 0). ν̇ is affine in f
/// (∂ν̇/∂f = M⁻¹B_T, constant), so f = −(M⁻¹B_T)⁻¹ ν̇(ζ, 0). `None` if B_T is singular.
pub fn cruise_thrust(model: &crate::Model, speed: f64) -> Option<[f64; 6]> {
    let mut zeta = [0.0; 12];
    zeta[2] = -10.0;
    zeta[6] = speed;
    let free = model.state_derivative(&zeta, &[0.0; 6], &[0.0; 3]);
    let a = model.thrust_acceleration_matrix();
    let a = nalgebra::Matrix6::from_fn(|i, j| a[i][j]);
    let rhs = nalgebra::Vector6::from_fn(|i, _| -free[6 + i]);
    let f = a.lu().solve(&rhs)?;
    f.iter()
        .all(|v| v.is_finite())
        .then(|| core::array::from_fn(|i| f[i]))
}

/// Electrical power of one thruster giving `thrust` newtons (Eq. 34), in watts.
#[inline]
pub fn thruster_power(model: &PowerModel, thrust: f64) -> f64 {
    let a = thrust.abs();
    model.power_coefficient * a * (a / model.thrust_coefficient).sqrt()
}

/// Σ_j P_j (Eq. 35), in watts.
#[inline]
pub fn total_power(model: &PowerModel, thrust: &[f64; 6]) -> f64 {
    thrust.iter().map(|f| thruster_power(model, *f)).sum()
}
