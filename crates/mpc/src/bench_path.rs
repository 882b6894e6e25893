//! `eompc bench solver --variant eo-pf`: EO-PF's solve times in the closed-loop style of
//! [`crate::bench`] — the controllers' model as the plant (RK4, zero-order hold), the
//! follower's own warm start and failure handling — along a path (the CLI gives the Blue
//! Endeavour inspection) from its start at rest.

use std::time::Instant;

use trajectory::PathGeometry;
use uuv::power::{total_power, PowerModel};
use uuv::{Model, VehicleParams, NX};

use crate::bench::{BenchReport, BenchStep, RunTotals};
use crate::controller::StepStatus;
use crate::mpc_solver::MpcError;
use crate::path_follower::{PathFollower, PathFollowerConfig};

/// RK4 substeps of the bench's plant per control period (as [`crate::bench`]).
const PLANT_SUBSTEPS: usize = 4;

/// Run EO-PF for `steps` control periods along `geometry`.
pub fn run_path_follower(
    params: &VehicleParams,
    config: PathFollowerConfig,
    geometry: PathGeometry,
    steps: usize,
) -> Result<BenchReport, MpcError> {
    let model = Model::controller(params).map_err(|e| MpcError::Vehicle(e.to_string()))?;
    let power = PowerModel::from_params(params);
    let dt = config.horizon.stage_s;
    let mut follower = PathFollower::new(config, params, geometry.clone(), None)?;
    let start = geometry.at(0.0);
    let mut x = [0.0; NX];
    x[..3].copy_from_slice(&start.position);
    x[5] = start.yaw;
    let mut records = Vec::with_capacity(steps);
    let mut energy_j = 0.0;
    let t0 = Instant::now();
    for k in 0..steps {
        let cmd = follower.step(&x, k as f64 * dt);
        let d = &cmd.diagnostics;
        records.push(BenchStep {
            solve_us: d.solve_time_us,
            derivatives_us: f64::NAN,
            factorization_us: f64::NAN,
            line_search_us: f64::NAN,
            iterations: d.iterations,
            ok: d.status == StepStatus::Solved,
        });
        energy_j += total_power(&power, &cmd.thrust) * dt;
        x = uuv::interval(&model, &x, &cmd.thrust, dt, PLANT_SUBSTEPS);
    }
    let wall_s = t0.elapsed().as_secs_f64();
    let on_path = geometry.at(follower.progress()).position;
    let final_position_error_m = (0..3)
        .map(|i| (x[i] - on_path[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    Ok(BenchReport::of_records(
        "EO-PF",
        records,
        RunTotals {
            energy_wh: energy_j / 3600.0,
            final_position_error_m,
            wall_s,
            interval_memo_hit_rate: f64::NAN,
        },
    ))
}
