//! `Vehicle` (the parameters of one vehicle) and `Model` (its dynamics, Eqs. 1–15): the
//! state derivative, the RK4 shooting interval and its exact Jacobians, from `uuv`.
//!
//! Frames and units throughout: the state ζ = [η; ν] has η = (x, y, z) in the world frame {I}
//! (m, z up, depth negative) and roll, pitch, yaw (rad); ν = (u, v, w) (m/s) and (p, q, r)
//! (rad/s) in the body frame {B} (x forward, y left, z up). Thrust f_T is one force per
//! thruster (N), in the order of the vehicle file's allocation matrix.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{fixed, matrix, vector, Vector};
use crate::error;

/// The embedded vehicle preset's name.
const PRESET: &str = "rexrov2";

/// One vehicle's parameters: mass, inertia, hydrostatics, added mass, damping, thrusters.
///
/// ``Vehicle.from_toml("rexrov2")`` is the embedded RexROV 2 (``configs/vehicles/rexrov2.toml``);
/// ``Vehicle.from_toml(path)`` reads and validates a vehicle file, with the CLI's messages.
#[pyclass(module = "eompc", frozen)]
#[derive(Clone)]
pub struct Vehicle {
    pub params: uuv::VehicleParams,
}

#[pymethods]
impl Vehicle {
    /// Vehicle.from_toml(source="rexrov2") -> Vehicle
    ///
    /// ``source``: the preset name ``"rexrov2"`` or the path of a vehicle TOML file.
    #[staticmethod]
    #[pyo3(signature = (source = None))]
    fn from_toml(source: Option<std::path::PathBuf>) -> PyResult<Self> {
        let path = source.as_deref().filter(|p| p.as_os_str() != PRESET);
        eompc_cli::cli::load::vehicle_params(path)
            .map(|params| Vehicle { params })
            .map_err(error::cli)
    }

    /// The vehicle's display name.
    #[getter]
    fn name(&self) -> String {
        self.params.name.clone()
    }

    /// Every parameter, as the vehicle file has them (SI units; frames as in the file's
    /// comments: body frame z up).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::convert::serialize(py, &self.params)
    }

    /// Each thruster's force limit (N).
    #[getter]
    fn max_thrust_n(&self) -> f64 {
        self.params.thrusters.max_thrust
    }

    fn __repr__(&self) -> String {
        format!("Vehicle({:?})", self.params.name)
    }
}

/// A vehicle's dynamics: ``Model(vehicle, kind="controller")`` is the controllers' model
/// (diagonal added mass, smooth |x|; exact derivatives by hand-derived code), ``kind="plant"``
/// the plant's (full added mass, exact |x|).
#[pyclass(module = "eompc", frozen)]
pub struct Model {
    model: uuv::Model,
}

/// The point (ζ, f_T, v_c) the model is evaluated at, each checked for its length.
fn point(
    state: &Vector<'_>,
    thrust: &Vector<'_>,
    current_world: Option<Vector<'_>>,
) -> PyResult<([f64; 12], [f64; 6], [f64; 3])> {
    let current =
        current_world.map_or(Ok([0.0; 3]), |c| fixed(&c, "current_world (m/s in {I})"))?;
    Ok((
        fixed(state, "state")?,
        fixed(thrust, "thrust (N)")?,
        current,
    ))
}

#[pymethods]
impl Model {
    #[new]
    #[pyo3(signature = (vehicle, kind = "controller"))]
    fn new(vehicle: &Vehicle, kind: &str) -> PyResult<Self> {
        let model = match kind {
            "controller" => uuv::Model::controller(&vehicle.params),
            "plant" => uuv::Model::plant(&vehicle.params),
            other => {
                return Err(error::message(format!(
                    "kind must be \"controller\" or \"plant\", got \"{other}\""
                )))
            }
        };
        model.map(|model| Model { model }).map_err(error::message)
    }

    /// state_derivative(state, thrust, current_world=None) -> ndarray (12,)
    ///
    /// ζ̇ = h(ζ, f_T, v_c) (Eq. 15), fully submerged: ``state`` ζ (12), ``thrust`` f_T (6, N),
    /// ``current_world`` v_c a constant current in {I} (3, m/s; none by default).
    #[pyo3(signature = (state, thrust, current_world = None))]
    fn state_derivative<'py>(
        &self,
        py: Python<'py>,
        state: Vector<'py>,
        thrust: Vector<'py>,
        current_world: Option<Vector<'py>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (zeta, f, c) = point(&state, &thrust, current_world)?;
        let d = self.model.state_derivative(&zeta, &f, &c);
        Ok(vector(py, &d))
    }

    /// rk4(state, thrust, dt, substeps=4, current_world=None) -> ndarray (12,)
    ///
    /// F(x, u): ``substeps`` RK4 steps of ``dt / substeps`` seconds with the thrust held (the
    /// controllers' shooting interval: dt = 0.2 s, 4 substeps).
    #[pyo3(signature = (state, thrust, dt, substeps = 4, current_world = None))]
    fn rk4<'py>(
        &self,
        py: Python<'py>,
        state: Vector<'py>,
        thrust: Vector<'py>,
        dt: f64,
        substeps: usize,
        current_world: Option<Vector<'py>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (x, u, c) = point(&state, &thrust, current_world)?;
        let next = uuv::rk4::interval_in_current(&self.model, &x, &u, dt, substeps, &c);
        Ok(vector(py, &next))
    }

    /// interval_jacobian(state, thrust, dt, substeps=4, current_world=None)
    ///     -> (x_next (12,), A (12, 12), B (12, 6))
    ///
    /// F(x, u) and its exact Jacobians A = ∂F/∂x, B = ∂F/∂u (B in state units per N).
    #[pyo3(signature = (state, thrust, dt, substeps = 4, current_world = None))]
    #[allow(clippy::type_complexity)]
    fn interval_jacobian<'py>(
        &self,
        py: Python<'py>,
        state: Vector<'py>,
        thrust: Vector<'py>,
        dt: f64,
        substeps: usize,
        current_world: Option<Vector<'py>>,
    ) -> PyResult<(
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray2<f64>>,
    )> {
        let (x, u, c) = point(&state, &thrust, current_world)?;
        let j = uuv::rk4::interval_jacobian_in_current(&self.model, &x, &u, dt, substeps, &c);
        Ok((vector(py, &j.x_next), matrix(py, &j.a), matrix(py, &j.b)))
    }
}
