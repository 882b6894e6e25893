//! Vehicle parameters (SPEC §2): read from TOML, validated, RexROV 2 embedded as a preset.

mod raw;

use crate::error::ParamsError;
use nalgebra::{Matrix3, Matrix6};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The RexROV 2 preset, embedded at build time.
pub const REXROV2_TOML: &str = include_str!("../../../../configs/vehicles/rexrov2.toml");
const REXROV2_SOURCE: &str = "configs/vehicles/rexrov2.toml (embedded)";

/// Everything the vehicle model and the plant need to know about one vehicle.
///
/// Built only through validation (`from_toml_*`, `rexrov2`, or serde, which validates too);
/// the fields are public for reading and for experiments, and [`VehicleParams::validate`]
/// checks them again.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "raw::RawParams", into = "raw::RawParams")]
pub struct VehicleParams {
    /// Display name.
    pub name: String,
    /// Mass, inertia, centre of gravity.
    pub rigid_body: RigidBody,
    /// Weight, buoyancy, centre of buoyancy, volume.
    pub hydrostatics: Hydrostatics,
    /// Added mass and damping.
    pub hydrodynamics: Hydrodynamics,
    /// Allocation matrix, rotor and power coefficients, limits.
    pub thrusters: Thrusters,
    /// Bounding box.
    pub dimensions: Dimensions,
}

/// Rigid-body inertia.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBody {
    /// m [kg].
    pub mass: f64,
    /// I_G about the centre of gravity [kg m²], products of inertia with the tensor's sign.
    pub inertia: [[f64; 3]; 3],
    /// r_G in the body frame [m] (the body origin; nonzero values only shift the gravity moment).
    pub center_of_gravity: [f64; 3],
}

/// Restoring forces (Eq. 8).
#[derive(Debug, Clone, PartialEq)]
pub struct Hydrostatics {
    /// W [N].
    pub weight: f64,
    /// B [N] when fully submerged.
    pub buoyancy: f64,
    /// r_B in the body frame [m].
    pub center_of_buoyancy: [f64; 3],
    /// Displaced volume [m³].
    pub volume: f64,
}

/// Added mass and damping, in our z-up (FLU) body frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Hydrodynamics {
    /// Full 6×6 M_A in the FLU body frame (converted from FRD on load when so declared).
    pub added_mass: [[f64; 6]; 6],
    /// diag(D_l) [N s/m, N m s/rad].
    pub linear_damping: [f64; 6],
    /// diag(D_q), multiplied by |ν_i| [N s²/m², N m s²/rad²].
    pub quadratic_damping: [f64; 6],
}

/// Thruster data.
#[derive(Debug, Clone, PartialEq)]
pub struct Thrusters {
    /// B_T: rows X Y Z K M N, columns thrusters 1…6.
    pub allocation: [[f64; 6]; 6],
    /// C_T of the plant's rotor model, thrust = C_T ω|ω|.
    pub rotor_coefficient: f64,
    /// C_f of the power model (Eq. 34).
    pub thrust_coefficient: f64,
    /// C_τ of the power model (Eq. 34).
    pub torque_coefficient: f64,
    /// Hardware limit per thruster [N].
    pub max_thrust: f64,
    /// Time constant of the first-order lag on rotor speed [s].
    pub time_constant: f64,
}

/// Bounding box [m].
#[derive(Debug, Clone, PartialEq)]
pub struct Dimensions {
    /// Along x.
    pub length: f64,
    /// Along y.
    pub width: f64,
    /// Along z.
    pub height: f64,
}

impl VehicleParams {
    /// The embedded RexROV 2 preset (`configs/vehicles/rexrov2.toml`).
    pub fn rexrov2() -> Result<Self, ParamsError> {
        Self::from_toml_str_named(REXROV2_TOML, REXROV2_SOURCE)
    }

    /// Parse and validate TOML text; errors name the source as "vehicle parameters".
    pub fn from_toml_str(text: &str) -> Result<Self, ParamsError> {
        Self::from_toml_str_named(text, "vehicle parameters")
    }

    /// Parse and validate TOML text; `source` names it in errors (a file name, say).
    pub fn from_toml_str_named(text: &str, source: &str) -> Result<Self, ParamsError> {
        let raw: raw::RawParams = toml::from_str(text).map_err(|e| ParamsError::Parse {
            source: source.to_string(),
            message: e.to_string(),
        })?;
        raw.into_params().map_err(|e| e.in_source(source))
    }

    /// Read, parse and validate a TOML file.
    pub fn from_toml_file(path: impl AsRef<Path>) -> Result<Self, ParamsError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| ParamsError::Read {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml_str_named(&text, &path.display().to_string())
    }

    /// Check every field (finite, positive where physical, M invertible).
    pub fn validate(&self) -> Result<(), ParamsError> {
        raw::validate(self).map_err(|e| e.in_source(&self.name))
    }

    /// M_R = blockdiag(m I₃, I_G) (Eq. 1).
    pub fn rigid_body_mass_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let i_g = Matrix3::from_fn(|r, c| self.rigid_body.inertia[r][c]);
        for k in 0..3 {
            m[(k, k)] = self.rigid_body.mass;
        }
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&i_g);
        m
    }

    /// The full added-mass matrix M_A (FLU body frame).
    pub fn added_mass_matrix(&self) -> Matrix6<f64> {
        Matrix6::from_fn(|r, c| self.hydrodynamics.added_mass[r][c])
    }

    /// B_T as a matrix.
    pub fn allocation_matrix(&self) -> Matrix6<f64> {
        Matrix6::from_fn(|r, c| self.thrusters.allocation[r][c])
    }

    /// C_p = C_τ / C_f of Eq. 34.
    pub fn power_coefficient(&self) -> f64 {
        self.thrusters.torque_coefficient / self.thrusters.thrust_coefficient
    }
}
