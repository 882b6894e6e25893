//! The solver on one instance (`solve_case`, as `eompc solve`) and the energy-optimal plan of
//! the whole inspection (`plan`, as `eompc plan`), each with the GIL released.

use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use eompc_cli::cli::{self, solve::HessianArg, CliError};
use mpc::{CaseResult, SolveCase};

use crate::argv::Argv;
use crate::convert::{rows, serialize, to_json, vector};
use crate::error;
use crate::vehicle::Vehicle;

/// `eompc plan`'s arguments.
#[derive(clap::Parser)]
struct Plan {
    #[command(flatten)]
    args: cli::plan::Args,
}

/// A solved case as `eompc solve --json` prints it, `U` (6, N_c) and `X` (12, N_p + 1) as arrays.
fn case_dict<'py>(py: Python<'py>, r: &CaseResult) -> PyResult<Bound<'py, PyAny>> {
    let d = serialize(py, r)?;
    let matrix = |m: &[Vec<f64>]| PyArray2::from_vec2(py, m).map_err(error::message);
    d.set_item("U", matrix(&r.u)?)?;
    d.set_item("X", matrix(&r.x)?)?;
    Ok(d)
}

/// solve_case(case, hessian="exact", vehicle=None) -> dict | list[dict]
///
/// One instance of the paper's NLP, cold-started as the IPOPT fixtures (``eompc solve``):
/// ``case`` is a dict ``{variant, config, s_init, s_target, f_prev}`` (states 12, thrust 6 in N)
/// or a list of them. Returns ``{status, objective, iterations, solve_time_us, U, X}`` (``U``
/// (6, N_c) thrust in N, ``X`` (12, N_p + 1) states, the fixtures' layout) for a dict, a list
/// of those for a list.
#[pyfunction]
#[pyo3(signature = (case, hessian = "exact", vehicle = None))]
pub fn solve_case<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
    hessian: &str,
    vehicle: Option<&Vehicle>,
) -> PyResult<Bound<'py, PyAny>> {
    let many = case.is_instance_of::<PyList>();
    let parse = |v: serde_json::Value, what: String| -> PyResult<SolveCase> {
        serde_json::from_value(v).map_err(|e| error::cli(CliError::context(what, e)))
    };
    let cases = match to_json(case)? {
        serde_json::Value::Array(items) => items
            .into_iter()
            .enumerate()
            .map(|(i, v)| parse(v, format!("case element {i}")))
            .collect::<PyResult<Vec<_>>>()?,
        v => vec![parse(v, "case".into())?],
    };
    let hessian = match hessian {
        "exact" => HessianArg::Exact,
        "gauss-newton" => HessianArg::GaussNewton,
        other => {
            return Err(error::message(format!(
                "hessian must be \"exact\" or \"gauss-newton\", got \"{other}\""
            )))
        }
    };
    let params = match vehicle {
        Some(v) => v.params.clone(),
        None => uuv::VehicleParams::rexrov2().map_err(error::message)?,
    };
    let settings = cli::solve::settings(hessian, false);
    let results = py
        .detach(|| cli::solve::solve_cases(&cases, &params, settings, "solve_case()"))
        .map_err(error::cli)?;
    if !many {
        return case_dict(py, &results[0]);
    }
    let list = PyList::empty(py);
    for r in &results {
        list.append(case_dict(py, r)?)?;
    }
    Ok(list.into_any())
}

/// plan(*, current=None, current_direction=None, config=None, overrides=None, vehicle=None,
///      trajectory=None, waypoints=None, refine=False) -> dict
///
/// The whole inspection as one optimal-control problem (``eompc plan``): the least thruster
/// energy that covers the path within the inspection limits and the time budget, optionally in
/// a known constant ``current`` (m/s) toward ``current_direction`` (degrees from +x toward +y).
/// Returns the summary ``--json`` prints (``energy_wh``, ``duration_s``, ``stages``,
/// ``kkt_residual``, …) and the plan: ``t`` (s), ``s`` (progress along the path, m), ``state``
/// (n, 12), ``thrust`` (n, 6, N), ``power_w``. Raises, as the CLI exits 2, if the solve did
/// not converge. Takes seconds (the preset: ≈ 9 s); the GIL is released meanwhile.
#[pyfunction]
#[pyo3(signature = (*, current = None, current_direction = None, config = None,
                    overrides = None, vehicle = None, trajectory = None, waypoints = None,
                    refine = false))]
#[allow(clippy::too_many_arguments)]
pub fn plan<'py>(
    py: Python<'py>,
    current: Option<f64>,
    current_direction: Option<f64>,
    config: Option<std::path::PathBuf>,
    overrides: Option<&Bound<'py, PyDict>>,
    vehicle: Option<std::path::PathBuf>,
    trajectory: Option<String>,
    waypoints: Option<std::path::PathBuf>,
    refine: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let mut argv = Argv::new("plan");
    argv.number("current", current);
    argv.number("current-direction", current_direction);
    argv.path("config", config);
    argv.overrides(overrides)?;
    argv.path("vehicle", vehicle);
    argv.text("trajectory", trajectory);
    argv.path("waypoints", waypoints);
    argv.switch("refine", refine);
    let args = argv.parse::<Plan>()?.args;
    let planned = py
        .detach(|| cli::plan::compute(&args))
        .map_err(error::cli)?;
    if let Some(err) = cli::plan::not_converged(&planned) {
        return Err(error::cli(err));
    }
    let d = serialize(py, &planned.summary)?;
    let p = &planned.outcome.solved.plan;
    d.set_item("t", vector(py, &p.t))?;
    d.set_item("s", vector(py, &p.sigma))?;
    d.set_item("state", rows(py, &p.states))?;
    d.set_item("thrust", rows(py, &p.thrust))?;
    d.set_item("power_w", vector(py, &p.power_w))?;
    Ok(d)
}
