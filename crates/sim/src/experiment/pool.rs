//! Runs executed on a pool of threads: each takes the next run from a shared counter, so the
//! order of the results is the order of the specs whatever the scheduling, and a run that
//! panics is reported as such while the others go on.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use mpc::{Controller, PathFollower};
use uuv::VehicleParams;

use super::{ControllerSpec, ExperimentError, RunResult, RunSpec};
use crate::closed_loop::{self, Metrics, Policy, World};

/// Run one spec; `on_step(step, steps)` is called after each control step.
pub fn run_one(
    spec: &RunSpec,
    params: &VehicleParams,
    on_step: &mut dyn FnMut(usize, usize),
) -> Result<RunResult, ExperimentError> {
    let started = Instant::now();
    let run = || spec.name.clone();
    let world =
        World::new(&spec.scenario).map_err(|error| ExperimentError::Run { run: run(), error })?;
    let mut policy = match &spec.controller {
        ControllerSpec::Idle => Policy::Idle,
        ControllerSpec::PathFollower(f) => {
            let failed = |message: String| ExperimentError::Controller {
                run: run(),
                message,
            };
            let traj = world
                .reference
                .trajectory()
                .ok_or_else(|| failed("the path follower needs a path, not a held pose".into()))?;
            let geometry = trajectory::PathGeometry::from_trajectory(traj)
                .map_err(|e| failed(format!("path: {e}")))?;
            // the time budget, unless the configuration gives one: the reference's duration
            // (as `eompc plan`'s)
            let mut config = f.config.clone();
            let budget = &mut config.inspection.time_budget_s;
            budget.get_or_insert(traj.duration());
            Policy::PathFollower(Box::new(
                PathFollower::new(config, params, geometry, f.plan.clone())
                    .map_err(|e| failed(e.to_string()))?,
            ))
        }
        ControllerSpec::Mpc(config) => Policy::Mpc(Box::new(
            Controller::new((**config).clone(), params).map_err(|e| {
                ExperimentError::Controller {
                    run: run(),
                    message: e.to_string(),
                }
            })?,
        )),
    };
    let log = closed_loop::run(&mut policy, &world, params, on_step)
        .map_err(|error| ExperimentError::Run { run: run(), error })?;
    Ok(RunResult {
        spec: spec.clone(),
        metrics: Metrics::of(&log),
        log,
        wall_s: started.elapsed().as_secs_f64(),
    })
}

/// The message of a caught panic.
pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".into())
}

/// Run every spec on `jobs` threads; `on_step()` is called after each control step of any run
/// (from the worker threads). The results come back in the order of `specs`.
pub fn run_all(
    specs: &[RunSpec],
    params: &VehicleParams,
    jobs: usize,
    on_step: &(dyn Fn() + Sync),
) -> Vec<Result<RunResult, ExperimentError>> {
    run_each(specs, params, jobs, on_step, &|_, outcome| outcome)
}

/// As [`run_all`], each outcome passed through `keep(index, outcome)` on its worker as soon as
/// the run ends, so that a long experiment keeps only what it needs of each run (a
/// campaign's record, not its log).
pub fn run_each<T: Send>(
    specs: &[RunSpec],
    params: &VehicleParams,
    jobs: usize,
    on_step: &(dyn Fn() + Sync),
    keep: &(dyn Fn(usize, Result<RunResult, ExperimentError>) -> T + Sync),
) -> Vec<T> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<T>>> = Mutex::new((0..specs.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..jobs.clamp(1, specs.len().max(1)) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some(spec) = specs.get(i) else {
                    break;
                };
                // A panic in the run or in what is kept of it is the run's.
                let kept = catch_unwind(AssertUnwindSafe(|| {
                    keep(i, run_one(spec, params, &mut |_, _| on_step()))
                }))
                .unwrap_or_else(|payload| {
                    let panicked = ExperimentError::Panicked {
                        run: spec.name.clone(),
                        message: panic_message(payload.as_ref()),
                    };
                    keep(i, Err(panicked))
                });
                results.lock().unwrap_or_else(|e| e.into_inner())[i] = Some(kept);
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_else(|e| e.into_inner())
        .into_iter()
        .map(|r| r.expect("every spec was run"))
        .collect()
}
