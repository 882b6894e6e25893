//! `import eompc`: the Rust stack from Python — the vehicle model, the plant, trajectories, the
//! study's controllers, closed-loop runs, the solver on one case and the energy-optimal plan.
//! Each function calls the code the CLI calls (the `eompc_cli` library and the crates), so a
//! result from Python is the CLI's result and a refusal the CLI's message. numpy arrays in and
//! out; the GIL is released around solves and runs.

mod argv;
mod controller;
mod convert;
mod error;
mod plant;
mod run;
mod solve;
mod trajectory;
mod vehicle;

use pyo3::prelude::*;

/// Energy-optimal model predictive control for underwater vehicles (RexROV 2).
#[pymodule]
fn eompc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("Error", m.py().get_type::<error::Error>())?;
    m.add_class::<vehicle::Vehicle>()?;
    m.add_class::<vehicle::Model>()?;
    m.add_class::<plant::Plant>()?;
    m.add_class::<trajectory::Trajectory>()?;
    m.add_class::<controller::Controller>()?;
    m.add_function(wrap_pyfunction!(run::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(solve::solve_case, m)?)?;
    m.add_function(wrap_pyfunction!(solve::plan, m)?)?;
    Ok(())
}
