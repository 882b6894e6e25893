//! `Controller`: one of the study's MPC controllers (`mpc::Controller`), configured as the CLI
//! configures it (`cli::load::controller_config`: the embedded TOML or a file, `--set`
//! overrides), sampling its own reference as in `eompc simulate`.

use std::path::Path;
use std::str::FromStr;
use std::sync::Mutex;

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use eompc_cli::cli::{load::controller_config, CliError};
use mpc::{ControllerConfig, Variant};
use sim::scenario::ReferenceSpec;

use crate::convert::{fixed, overrides as override_args, serialize, vector, Vector};
use crate::error;
use crate::trajectory::Trajectory;
use crate::vehicle::Vehicle;

/// Controller(config, overrides=None, trajectory=None, vehicle=None)
///
/// ``config``: a variant (``"co-mpc1"``, ``"eo-mpc1"``, ``"eo-mpc2"``, ``"eo-mpc3"``: the
/// embedded ``configs/controllers/*.toml``) or the path of a controller TOML file.
/// ``overrides``: ``{"solver.tol": 1e-6, ...}``, as the CLI's ``--set key=value``.
/// ``trajectory``: the reference it samples (default the Blue Endeavour preset); ``vehicle``:
/// its model's parameters (default RexROV 2).
#[pyclass(module = "eompc")]
pub struct Controller {
    // A Mutex only to make the class Sync (the solver keeps scratch space in RefCells); the
    // methods that step take `&mut self`, so it is never locked.
    controller: Mutex<mpc::Controller>,
    reference: Py<Trajectory>,
}

/// The configuration `config` names: a variant's embedded one, or a file's.
fn configuration(config: &str, overrides: &[String]) -> Result<ControllerConfig, CliError> {
    if let Ok(variant) = Variant::from_str(config) {
        return controller_config(variant, None, overrides);
    }
    let path = Path::new(config);
    if !path.is_file() {
        return Err(CliError(format!(
            "`{config}` is neither a controller variant (co-mpc1, eo-mpc1, eo-mpc2, eo-mpc3) \
             nor a controller configuration file"
        )));
    }
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::context(format!("cannot read {config}"), e))?;
    ControllerConfig::with_overrides(&text, config, overrides).map_err(|e| CliError(e.to_string()))
}

impl Controller {
    fn inner(&mut self) -> &mut mpc::Controller {
        self.controller.get_mut().unwrap_or_else(|e| e.into_inner())
    }

    fn shared(&self) -> std::sync::MutexGuard<'_, mpc::Controller> {
        self.controller.lock().unwrap_or_else(|e| e.into_inner())
    }
}

#[pymethods]
impl Controller {
    #[new]
    #[pyo3(signature = (config, overrides = None, trajectory = None, vehicle = None))]
    fn new(
        py: Python<'_>,
        config: std::path::PathBuf,
        overrides: Option<&Bound<'_, PyDict>>,
        trajectory: Option<Py<Trajectory>>,
        vehicle: Option<&Vehicle>,
    ) -> PyResult<Self> {
        let set = override_args(overrides)?;
        let cfg = configuration(&config.to_string_lossy(), &set).map_err(error::cli)?;
        let params = match vehicle {
            Some(v) => v.params.clone(),
            None => uuv::VehicleParams::rexrov2().map_err(error::message)?,
        };
        let controller = mpc::Controller::new(cfg, &params).map_err(error::message)?;
        let reference = match trajectory {
            Some(t) => t,
            None => Py::new(
                py,
                Trajectory::load(ReferenceSpec::Preset("blue-endeavour".into()))?,
            )?,
        };
        Ok(Controller {
            controller: Mutex::new(controller),
            reference,
        })
    }

    /// step(state, t) -> (thrust, diagnostics)
    ///
    /// One control step for the measured ``state`` ζ (12) at ``t`` seconds since the
    /// reference started: the thrust to hold until the next step (6, N) and the step's
    /// diagnostics (status, solver status, iterations, solve time in µs, the command's source,
    /// the failure action; ``target`` is the reference it steered to). Always a safe command.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        state: Vector<'py>,
        t: f64,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyAny>)> {
        let measured: [f64; 12] = fixed(&state, "state")?;
        let reference = self.reference.get();
        let controller = self.controller.get_mut().unwrap_or_else(|e| e.into_inner());
        let command = py.detach(|| controller.step(&measured, t, &reference.reference));
        let diagnostics = serialize(py, &command.diagnostics)?;
        diagnostics.set_item("target", vector(py, &command.target))?;
        Ok((vector(py, &command.thrust), diagnostics))
    }

    /// Forget the warm start, the last plan and any relaxation.
    fn reset(&mut self) {
        self.inner().reset();
    }

    /// The control period Δt (s).
    #[getter]
    fn interval_s(&self) -> f64 {
        self.shared().interval()
    }

    /// The variant's slug.
    #[getter]
    fn variant(&self) -> &'static str {
        self.shared().config().variant.slug()
    }

    /// Every field of the configuration in use (what ``simulate --out`` writes as controller.toml).
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        serialize(py, self.shared().config())
    }
}
