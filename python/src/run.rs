//! `simulate(...)`: one closed-loop run, exactly `eompc simulate` (the same argument parser,
//! the same run spec, `sim::experiment::run_one`), its log as numpy arrays and its metrics as
//! the dict `--json` prints.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use eompc_cli::cli::output::write_result;
use eompc_cli::cli::simulate as cli_simulate;
use sim::closed_loop::Log;

use crate::argv::Argv;
use crate::convert::{rows, serialize, vector};
use crate::error;
use crate::trajectory::Trajectory;
use crate::vehicle::Vehicle;

/// `eompc simulate`'s arguments.
#[derive(clap::Parser)]
struct Simulate {
    #[command(flatten)]
    args: cli_simulate::Args,
}

/// A column of the log.
fn column<'py, T: numpy::Element>(
    py: Python<'py>,
    log: &Log,
    f: impl Fn(&sim::closed_loop::LogRow) -> T,
) -> Bound<'py, PyArray1<T>> {
    PyArray1::from_vec(py, log.rows.iter().map(f).collect())
}

/// The log as a dict of arrays: one row per control step (the end state apart, under "end").
fn log_dict<'py>(py: Python<'py>, log: &Log) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let r = &log.rows;
    d.set_item("t", column(py, log, |row| row.t))?;
    d.set_item(
        "state",
        rows(py, &r.iter().map(|x| x.state).collect::<Vec<_>>()),
    )?;
    d.set_item(
        "reference",
        rows(py, &r.iter().map(|x| x.reference).collect::<Vec<_>>()),
    )?;
    d.set_item(
        "command",
        rows(py, &r.iter().map(|x| x.command).collect::<Vec<_>>()),
    )?;
    d.set_item(
        "thrust",
        rows(py, &r.iter().map(|x| x.thrust).collect::<Vec<_>>()),
    )?;
    let power: Vec<[f64; 6]> = r.iter().map(|x| x.thruster_power_w).collect();
    d.set_item("thruster_power_w", rows(py, &power))?;
    d.set_item("total_power_w", column(py, log, |x| x.total_power_w))?;
    d.set_item("system_power_w", column(py, log, |x| x.system_power_w))?;
    d.set_item("energy_wh", column(py, log, |x| x.energy_wh))?;
    d.set_item("position_error_m", column(py, log, |x| x.position_error_m))?;
    d.set_item(
        "orientation_error_deg",
        column(py, log, |x| x.orientation_error_deg),
    )?;
    d.set_item(
        "linear_velocity_error_mps",
        column(py, log, |x| x.linear_velocity_error_mps),
    )?;
    d.set_item(
        "angular_velocity_error_radps",
        column(py, log, |x| x.angular_velocity_error_radps),
    )?;
    d.set_item("iterations", column(py, log, |x| x.iterations as i64))?;
    d.set_item("solve_time_us", column(py, log, |x| x.solve_time_us))?;
    d.set_item("predicted_cost", column(py, log, |x| x.predicted_cost))?;
    d.set_item(
        "status",
        serialize(py, &r.iter().map(|x| x.status).collect::<Vec<_>>())?,
    )?;
    d.set_item(
        "solver_status",
        r.iter()
            .map(|x| x.solver_status.clone())
            .collect::<Vec<_>>(),
    )?;
    d.set_item(
        "source",
        serialize(py, &r.iter().map(|x| x.source).collect::<Vec<_>>())?,
    )?;
    let end = PyDict::new(py);
    end.set_item("t", log.end.t)?;
    end.set_item("state", vector(py, &log.end.state))?;
    end.set_item("velocity_world", vector(py, &log.end.velocity_world))?;
    end.set_item("energy_wh", log.end.energy_wh)?;
    d.set_item("end", end)?;
    d.set_item("interval_s", log.interval_s)?;
    d.set_item("policy", log.policy.clone())?;
    Ok(d)
}

/// simulate(controller, *, scenario=None, current=None, current_direction=None, duration=None,
///          start=None, vehicle=None, log_rate=None, step=None, thruster_lag=True,
///          partial_submersion=True, config=None, overrides=None, plan=None, trajectory=None,
///          waypoints=None, delay=None, out=None) -> dict
///
/// One closed-loop run, as ``eompc simulate --controller CONTROLLER ...`` with the same
/// meaning, defaults and refusals for each argument: ``current`` (m/s) toward
/// ``current_direction`` (degrees from +x toward +y), ``duration`` (s), ``start`` (x, y, z in
/// {I}, m), ``step`` (the plant's, s), ``delay`` (``"none"``, ``"measured"`` or seconds),
/// ``overrides`` (``--set``, a dict), ``vehicle`` (a path or a ``Vehicle``), ``trajectory`` (a
/// preset name or a ``Trajectory``), ``out`` (write the run's folder as ``--out`` does).
///
/// Returns the log as arrays (``t`` (n,), ``state``/``reference`` (n, 12), ``command``/
/// ``thrust``/``thruster_power_w`` (n, 6), errors, power, energy, solver columns), ``end``
/// (the state after the last step), ``metrics`` (the dict ``--json`` prints) and ``wall_s``.
/// The GIL is released while the run goes.
#[pyfunction]
#[pyo3(signature = (controller, *, scenario = None, current = None, current_direction = None,
                    duration = None, start = None, vehicle = None, log_rate = None, step = None,
                    thruster_lag = true, partial_submersion = true, config = None,
                    overrides = None, plan = None, trajectory = None, waypoints = None,
                    delay = None, out = None))]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    controller: &str,
    scenario: Option<std::path::PathBuf>,
    current: Option<f64>,
    current_direction: Option<f64>,
    duration: Option<f64>,
    start: Option<[f64; 3]>,
    vehicle: Option<&Bound<'py, PyAny>>,
    log_rate: Option<f64>,
    step: Option<f64>,
    thruster_lag: bool,
    partial_submersion: bool,
    config: Option<std::path::PathBuf>,
    overrides: Option<&Bound<'py, PyDict>>,
    plan: Option<std::path::PathBuf>,
    trajectory: Option<&Bound<'py, PyAny>>,
    waypoints: Option<std::path::PathBuf>,
    delay: Option<&Bound<'py, PyAny>>,
    out: Option<std::path::PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut argv = Argv::new("simulate");
    argv.text("controller", Some(controller.to_string()));
    argv.path("scenario", scenario);
    argv.number("current", current);
    argv.number("current-direction", current_direction);
    argv.number("duration", duration);
    argv.text(
        "start",
        start.map(|p| p.map(crate::convert::number).join(",")),
    );
    // A `Vehicle` replaces the parameters the run would load; a path goes to `--vehicle`.
    let given_vehicle = match vehicle.map(|v| (v, v.cast::<Vehicle>())) {
        Some((_, Ok(v))) => Some(v.get().clone()),
        Some((path, Err(_))) => {
            argv.path("vehicle", Some(path.extract()?));
            None
        }
        None => None,
    };
    argv.number("log-rate", log_rate);
    argv.number("step", step);
    argv.switch("no-thruster-lag", !thruster_lag);
    argv.switch("no-partial-submersion", !partial_submersion);
    argv.path("config", config);
    argv.overrides(overrides)?;
    argv.path("plan", plan);
    reference_flags(&mut argv, trajectory)?;
    argv.path("waypoints", waypoints);
    if let Some(d) = delay {
        let text = match d.extract::<f64>() {
            Ok(seconds) => crate::convert::number(seconds),
            Err(_) => d.extract::<String>()?,
        };
        argv.text("delay", Some(text));
    }
    let args = argv.parse::<Simulate>()?.args;
    let (params, spec) = cli_simulate::run_spec(&args).map_err(error::cli)?;
    let params = given_vehicle.map_or(params, |v| v.params);
    let result = py
        .detach(|| sim::experiment::run_one(&spec, &params, &mut |_, _| {}))
        .map_err(error::message)?;
    if let Some(dir) = &out {
        write_result(dir, &result).map_err(error::cli)?;
    }
    let d = log_dict(py, &result.log)?;
    d.set_item("metrics", serialize(py, &result.metrics)?)?;
    d.set_item("wall_s", result.wall_s)?;
    Ok(d)
}

/// `--trajectory NAME` or `--waypoints FILE` from a name or a [`Trajectory`].
fn reference_flags(argv: &mut Argv, trajectory: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
    let Some(t) = trajectory else {
        return Ok(());
    };
    match t.cast::<Trajectory>() {
        Ok(t) => match &t.get().spec {
            sim::scenario::ReferenceSpec::Preset(name) => {
                argv.text("trajectory", Some(name.clone()))
            }
            sim::scenario::ReferenceSpec::Waypoints(p) => argv.path("waypoints", Some(p.clone())),
            sim::scenario::ReferenceSpec::Hold { .. } => {
                return Err(error::message(
                    "trajectory: a held pose is given by a scenario file",
                ))
            }
        },
        Err(_) => argv.text("trajectory", Some(t.extract::<String>()?)),
    }
    Ok(())
}
