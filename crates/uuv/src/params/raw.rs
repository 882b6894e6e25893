//! The TOML form of [`VehicleParams`]: plain vectors, checked field by field on conversion.

use super::{Dimensions, Hydrodynamics, Hydrostatics, RigidBody, Thrusters, VehicleParams};
use crate::error::FieldError;
use serde::{Deserialize, Serialize};

/// The body frame a matrix is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum Frame {
    /// x forward, y left, z up (ours).
    Flu,
    /// x forward, y right, z down (UUV Simulator's hydrodynamic plugin).
    Frd,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawParams {
    name: String,
    rigid_body: RawRigidBody,
    hydrostatics: RawHydrostatics,
    hydrodynamics: RawHydrodynamics,
    thrusters: RawThrusters,
    dimensions: RawDimensions,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRigidBody {
    mass: f64,
    inertia: Vec<Vec<f64>>,
    center_of_gravity: Vec<f64>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHydrostatics {
    weight: f64,
    buoyancy: f64,
    center_of_buoyancy: Vec<f64>,
    volume: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHydrodynamics {
    added_mass_frame: Frame,
    added_mass: Vec<Vec<f64>>,
    linear_damping: Vec<f64>,
    quadratic_damping: Vec<f64>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawThrusters {
    allocation: Vec<Vec<f64>>,
    rotor_coefficient: f64,
    thrust_coefficient: f64,
    torque_coefficient: f64,
    max_thrust: f64,
    time_constant: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDimensions {
    length: f64,
    width: f64,
    height: f64,
}

/// S = diag(1, −1, −1, 1, −1, −1): FRD ↔ FLU for a 6-vector.
const FRD_TO_FLU: [f64; 6] = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];

fn vector<const N: usize>(field: &str, v: &[f64]) -> Result<[f64; N], FieldError> {
    if v.len() != N {
        return Err(FieldError::new(
            field,
            format!("expected {N} numbers, got {}", v.len()),
        ));
    }
    let mut out = [0.0; N];
    for (i, (o, x)) in out.iter_mut().zip(v).enumerate() {
        if !x.is_finite() {
            return Err(FieldError::new(field, format!("element {i} is not finite")));
        }
        *o = *x;
    }
    Ok(out)
}

fn matrix<const N: usize>(field: &str, m: &[Vec<f64>]) -> Result<[[f64; N]; N], FieldError> {
    if m.len() != N || m.iter().any(|row| row.len() != N) {
        let shape: Vec<String> = m.iter().map(|r| r.len().to_string()).collect();
        return Err(FieldError::new(
            field,
            format!(
                "expected a square {N}x{N} matrix ({N} rows of {N} numbers), got {} rows of lengths [{}]",
                m.len(),
                shape.join(", ")
            ),
        ));
    }
    let mut out = [[0.0; N]; N];
    for (r, row) in m.iter().enumerate() {
        out[r] = vector::<N>(&format!("{field}[{r}]"), row)?;
    }
    Ok(out)
}

fn positive(field: &str, x: f64) -> Result<f64, FieldError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(FieldError::new(
            field,
            format!("must be positive and finite, got {x}"),
        ))
    }
}

fn non_negative(field: &str, x: f64) -> Result<f64, FieldError> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(FieldError::new(
            field,
            format!("must be zero or positive and finite, got {x}"),
        ))
    }
}

fn non_negative_vector<const N: usize>(field: &str, v: &[f64]) -> Result<[f64; N], FieldError> {
    let out = vector::<N>(field, v)?;
    if let Some(i) = out.iter().position(|x| *x < 0.0) {
        return Err(FieldError::new(
            field,
            format!(
                "element {i} is {}: damping is written positive here (UUV Simulator writes it negative)",
                out[i]
            ),
        ));
    }
    Ok(out)
}

impl RawParams {
    /// Convert to typed parameters, checking every field.
    pub(crate) fn into_params(self) -> Result<VehicleParams, FieldError> {
        let frame = self.hydrodynamics.added_mass_frame;
        let mut added_mass =
            matrix::<6>("hydrodynamics.added_mass", &self.hydrodynamics.added_mass)?;
        if frame == Frame::Frd {
            for (r, row) in added_mass.iter_mut().enumerate() {
                for (c, a) in row.iter_mut().enumerate() {
                    *a *= FRD_TO_FLU[r] * FRD_TO_FLU[c];
                }
            }
        }
        let params = VehicleParams {
            name: self.name,
            rigid_body: RigidBody {
                mass: positive("rigid_body.mass", self.rigid_body.mass)?,
                inertia: matrix::<3>("rigid_body.inertia", &self.rigid_body.inertia)?,
                center_of_gravity: vector::<3>(
                    "rigid_body.center_of_gravity",
                    &self.rigid_body.center_of_gravity,
                )?,
            },
            hydrostatics: Hydrostatics {
                weight: non_negative("hydrostatics.weight", self.hydrostatics.weight)?,
                buoyancy: non_negative("hydrostatics.buoyancy", self.hydrostatics.buoyancy)?,
                center_of_buoyancy: vector::<3>(
                    "hydrostatics.center_of_buoyancy",
                    &self.hydrostatics.center_of_buoyancy,
                )?,
                volume: positive("hydrostatics.volume", self.hydrostatics.volume)?,
            },
            hydrodynamics: Hydrodynamics {
                added_mass,
                linear_damping: non_negative_vector::<6>(
                    "hydrodynamics.linear_damping",
                    &self.hydrodynamics.linear_damping,
                )?,
                quadratic_damping: non_negative_vector::<6>(
                    "hydrodynamics.quadratic_damping",
                    &self.hydrodynamics.quadratic_damping,
                )?,
            },
            thrusters: Thrusters {
                allocation: matrix::<6>("thrusters.allocation", &self.thrusters.allocation)?,
                rotor_coefficient: positive(
                    "thrusters.rotor_coefficient",
                    self.thrusters.rotor_coefficient,
                )?,
                thrust_coefficient: positive(
                    "thrusters.thrust_coefficient",
                    self.thrusters.thrust_coefficient,
                )?,
                torque_coefficient: positive(
                    "thrusters.torque_coefficient",
                    self.thrusters.torque_coefficient,
                )?,
                max_thrust: positive("thrusters.max_thrust", self.thrusters.max_thrust)?,
                time_constant: positive("thrusters.time_constant", self.thrusters.time_constant)?,
            },
            dimensions: Dimensions {
                length: positive("dimensions.length", self.dimensions.length)?,
                width: positive("dimensions.width", self.dimensions.width)?,
                height: positive("dimensions.height", self.dimensions.height)?,
            },
        };
        check_physics(&params)?;
        Ok(params)
    }
}

/// Checks that need more than one field: the inertia tensor and the total mass matrix.
fn check_physics(p: &VehicleParams) -> Result<(), FieldError> {
    let i_g = nalgebra::Matrix3::from_fn(|r, c| p.rigid_body.inertia[r][c]);
    let asym = (i_g - i_g.transpose()).abs().max();
    if asym > 1e-9 * i_g.abs().max() {
        return Err(FieldError::new(
            "rigid_body.inertia",
            format!("must be symmetric (largest asymmetry {asym})"),
        ));
    }
    if i_g.cholesky().is_none() {
        return Err(FieldError::new(
            "rigid_body.inertia",
            "must be positive definite",
        ));
    }
    let m = p.rigid_body_mass_matrix() + p.added_mass_matrix();
    let sym = (m + m.transpose()) * 0.5;
    if sym.cholesky().is_none() || m.try_inverse().is_none() {
        return Err(FieldError::new(
            "hydrodynamics.added_mass",
            "M_R + M_A must be positive definite (and invertible)",
        ));
    }
    Ok(())
}

/// Validate typed parameters again (they may have been edited after loading).
pub(crate) fn validate(p: &VehicleParams) -> Result<(), FieldError> {
    RawParams::from(p.clone()).into_params().map(|_| ())
}

impl From<VehicleParams> for RawParams {
    fn from(p: VehicleParams) -> Self {
        let rows6 = |m: [[f64; 6]; 6]| m.iter().map(|r| r.to_vec()).collect();
        RawParams {
            name: p.name,
            rigid_body: RawRigidBody {
                mass: p.rigid_body.mass,
                inertia: p.rigid_body.inertia.iter().map(|r| r.to_vec()).collect(),
                center_of_gravity: p.rigid_body.center_of_gravity.to_vec(),
            },
            hydrostatics: RawHydrostatics {
                weight: p.hydrostatics.weight,
                buoyancy: p.hydrostatics.buoyancy,
                center_of_buoyancy: p.hydrostatics.center_of_buoyancy.to_vec(),
                volume: p.hydrostatics.volume,
            },
            hydrodynamics: RawHydrodynamics {
                added_mass_frame: Frame::Flu,
                added_mass: rows6(p.hydrodynamics.added_mass),
                linear_damping: p.hydrodynamics.linear_damping.to_vec(),
                quadratic_damping: p.hydrodynamics.quadratic_damping.to_vec(),
            },
            thrusters: RawThrusters {
                allocation: rows6(p.thrusters.allocation),
                rotor_coefficient: p.thrusters.rotor_coefficient,
                thrust_coefficient: p.thrusters.thrust_coefficient,
                torque_coefficient: p.thrusters.torque_coefficient,
                max_thrust: p.thrusters.max_thrust,
                time_constant: p.thrusters.time_constant,
            },
            dimensions: RawDimensions {
                length: p.dimensions.length,
                width: p.dimensions.width,
                height: p.dimensions.height,
            },
        }
    }
}

impl TryFrom<RawParams> for VehicleParams {
    type Error = String;
    fn try_from(raw: RawParams) -> Result<Self, String> {
        raw.into_params().map_err(|e| e.to_string())
    }
}
