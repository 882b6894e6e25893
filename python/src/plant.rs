//! `Plant`: the high-fidelity simulator the controllers are tested in (`sim::plant`): full
//! added mass, the current, lagged and saturated thrusters, partial submersion, fixed-step RK4.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use sim::current::OceanCurrent;
use sim::plant::thrusters::CommandFlags;
use sim::plant::PlantConfig;

use crate::convert::{fixed, vector, Vector};
use crate::error;
use crate::vehicle::Vehicle;

/// Where a plant starts unless told: at rest and level, 5 m deep above the origin of {I}.
const DEFAULT_START: [f64; 12] = [0.0, 0.0, -5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];

/// Plant(vehicle, current=0.0, current_direction=90.0, step=0.002, thruster_lag=True,
///       partial_submersion=True, state=None)
///
/// ``current``: speed (m/s) of a steady horizontal current flowing toward ``current_direction``
/// (degrees from +x toward +y in {I}; 90 is the study's +y). ``step``: the fixed RK4 step (s).
/// ``state``: ζ(0) = [η; ν] (12; default at rest and level at (0, 0, −5) m). The rotors start
/// at rest and the energy at 0.
#[pyclass(module = "eompc")]
pub struct Plant {
    plant: sim::plant::Plant,
}

fn flags<'py>(py: Python<'py>, f: &CommandFlags) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("saturated", f.saturated.to_vec())?;
    d.set_item("non_finite", f.non_finite.to_vec())?;
    Ok(d)
}

#[pymethods]
impl Plant {
    #[new]
    #[pyo3(signature = (vehicle, current = 0.0, current_direction = 90.0, step = 0.002,
                        thruster_lag = true, partial_submersion = true, state = None))]
    fn new(
        vehicle: &Vehicle,
        current: f64,
        current_direction: f64,
        step: f64,
        thruster_lag: bool,
        partial_submersion: bool,
        state: Option<Vector<'_>>,
    ) -> PyResult<Self> {
        let config = PlantConfig {
            step,
            current: OceanCurrent::horizontal(current, current_direction),
            thruster_lag,
            partial_submersion,
            ..PlantConfig::default()
        };
        let start = state.map_or(Ok(DEFAULT_START), |s| fixed(&s, "state"))?;
        sim::plant::Plant::new(&vehicle.params, config, start)
            .map(|plant| Plant { plant })
            .map_err(error::message)
    }

    /// step(thrust) -> dict
    ///
    /// One fixed step with the command ``thrust`` (6, N) held. Returns which thrusters were
    /// saturated at their limit and which commands were not finite (those are taken as 0).
    fn step<'py>(&mut self, py: Python<'py>, thrust: Vector<'py>) -> PyResult<Bound<'py, PyDict>> {
        let cmd: [f64; 6] = fixed(&thrust, "thrust (N)")?;
        let f = self.plant.step(&cmd).map_err(error::message)?;
        flags(py, &f)
    }

    /// advance(thrust, duration) -> dict
    ///
    /// Hold ``thrust`` (6, N) for ``duration`` seconds (whole steps, then one shorter step), as
    /// the closed loop does between control instants.
    fn advance<'py>(
        &mut self,
        py: Python<'py>,
        thrust: Vector<'py>,
        duration: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let cmd: [f64; 6] = fixed(&thrust, "thrust (N)")?;
        let plant = &mut self.plant;
        let f = py
            .detach(|| plant.advance(&cmd, duration))
            .map_err(error::message)?;
        flags(py, &f)
    }

    /// The true state ζ = [η; ν] (12).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.plant.state())
    }

    /// Simulated time (s).
    #[getter]
    fn time(&self) -> f64 {
        self.plant.time()
    }

    /// The thrust each thruster gives now (6, N; lags the command).
    #[getter]
    fn thrust<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.plant.thrust())
    }

    /// Rotor speeds (6, rad/s).
    #[getter]
    fn rotor_speeds<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.plant.rotor_speeds())
    }

    /// Energy drawn by the thrusters so far (Wh, Eq. 34 on the actual thrust).
    #[getter]
    fn energy_wh(&self) -> f64 {
        self.plant.energy_wh()
    }

    /// The vehicle's velocity over ground in {I} (3, m/s).
    #[getter]
    fn velocity_world<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &self.plant.velocity_world())
    }
}
