//! `Trajectory`: the reference ζ_d(t) a controller follows (crate `trajectory`, loaded as the
//! closed loop loads it): a preset such as the Blue Endeavour inspection, or a waypoint file.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use mpc::ReferenceSource;
use sim::scenario::{Reference, ReferenceSpec};

use crate::convert::{rows, vector, Vector};
use crate::error;

/// A timed reference: ``Trajectory.preset("blue-endeavour")`` or
/// ``Trajectory.from_waypoints(path)`` (UUV Simulator's YAML, or the same keys in TOML).
///
/// ``sample(t)`` gives ζ_d(t) = [η_d; ν_d] in the state's frames and units (positions in {I},
/// m, z up; angles rad; twist in {B}); t in seconds since the trajectory's start.
#[pyclass(module = "eompc", frozen)]
pub struct Trajectory {
    pub spec: ReferenceSpec,
    pub reference: Reference,
}

impl Trajectory {
    /// Load `spec` as a closed-loop run does.
    pub fn load(spec: ReferenceSpec) -> PyResult<Self> {
        let reference = spec.load().map_err(error::message)?;
        Ok(Trajectory { spec, reference })
    }
}

#[pymethods]
impl Trajectory {
    /// Trajectory.preset(name="blue-endeavour") -> Trajectory
    #[staticmethod]
    #[pyo3(signature = (name = "blue-endeavour"))]
    fn preset(name: &str) -> PyResult<Self> {
        Self::load(ReferenceSpec::Preset(name.into()))
    }

    /// Trajectory.from_waypoints(path) -> Trajectory
    #[staticmethod]
    fn from_waypoints(path: std::path::PathBuf) -> PyResult<Self> {
        Self::load(ReferenceSpec::Waypoints(path))
    }

    /// Names of the presets.
    #[staticmethod]
    fn presets() -> Vec<&'static str> {
        trajectory::PRESETS.iter().map(|p| p.name).collect()
    }

    /// How long the trajectory lasts (s).
    #[getter]
    fn duration(&self) -> Option<f64> {
        self.reference.duration()
    }

    /// The preset's name or the file.
    #[getter]
    fn name(&self) -> String {
        self.spec.label()
    }

    /// sample(t) -> ndarray (12,) for a number t, (n, 12) for n times
    #[pyo3(signature = (t))]
    fn sample<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        if let Ok(t) = t.extract::<f64>() {
            let one: Bound<'py, PyArray1<f64>> = vector(py, &self.reference.reference(t));
            return Ok(one.into_any());
        }
        let times: Vector<'py> = t.extract()?;
        let zeta: Vec<[f64; 12]> = times
            .as_array()
            .iter()
            .map(|&t| self.reference.reference(t))
            .collect();
        let many: Bound<'py, PyArray2<f64>> = rows(py, &zeta);
        Ok(many.into_any())
    }

    fn __repr__(&self) -> String {
        format!("Trajectory({:?})", self.spec.label())
    }
}
