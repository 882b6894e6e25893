//! The non-uniform shooting grid (first interval the control period, the rest `stage_s`):
//! with equal intervals it is the uniform grid, step for step (bit for bit with one target,
//! to rounding with the preview); at 50 Hz it keeps the 3 s
//! horizon and the tracking of 5 Hz, where the uniform grid's 0.3 s horizon loses the path.

mod common;

use mpc::{Controller, Variant};
use sim::closed_loop::Log;
use sim::scenario::{ReferenceSpec, Scenario};

fn controller(overrides: &[&str]) -> Controller {
    common::controller(Variant::EoMpc1, overrides)
}

fn inspection(duration_s: f64, overrides: &[&str]) -> Log {
    let mut s = Scenario::new(ReferenceSpec::Preset("blue-endeavour".into()));
    s.duration_s = Some(duration_s);
    common::run_controller(controller(overrides), &s)
}

#[test]
fn equal_intervals_give_the_uniform_grid() {
    for mode in ["constant", "preview"] {
        let m = format!("reference.mode=\"{mode}\"");
        let uniform = inspection(30.0, &[&m]);
        let grid = inspection(30.0, &[&m, "horizon.stage_s=0.2"]);
        assert_eq!(uniform.rows.len(), grid.rows.len());
        // the node times Δt + (k − 1)h and kΔt differ in the last bit, so the preview's
        // samples do: equal to rounding, not bit for bit
        let mut worst = (0.0f64, 0.0f64);
        for (a, b) in uniform.rows.iter().zip(&grid.rows) {
            for j in 0..6 {
                worst.0 = worst.0.max((a.command[j] - b.command[j]).abs());
            }
            for i in 0..12 {
                worst.1 = worst.1.max((a.state[i] - b.state[i]).abs());
            }
        }
        assert!(
            worst.0 < 1e-6 && worst.1 < 1e-9,
            "{mode}: thrust {:e} N, state {:e}",
            worst.0,
            worst.1
        );
        if mode == "constant" {
            assert!(uniform
                .rows
                .iter()
                .zip(&grid.rows)
                .all(|(a, b)| a.command == b.command));
        }
    }
}

fn position_mae(log: &Log) -> f64 {
    log.rows.iter().map(|r| r.position_error_m).sum::<f64>() / log.rows.len() as f64
}

#[test]
fn at_50_hz_the_grid_keeps_the_horizon_and_the_tracking() {
    let form = controller(&["rate_hz=50", "horizon.stage_s=0.2", "horizon.prediction=16"])
        .mpc()
        .nlp()
        .formulation()
        .clone();
    assert!(
        (form.horizon_length() - 3.02).abs() < 1e-12,
        "{}",
        form.horizon_length()
    );
    assert!((form.interval_of(0) - 0.02).abs() < 1e-15 && form.interval_of(1) == 0.2);
    let at_5 = position_mae(&inspection(40.0, &[]));
    let grid = inspection(
        40.0,
        &["rate_hz=50", "horizon.stage_s=0.2", "horizon.prediction=16"],
    );
    let uniform = inspection(40.0, &["rate_hz=50"]);
    let (g, u) = (position_mae(&grid), position_mae(&uniform));
    assert!(
        g <= 1.1 * at_5,
        "50 Hz on the grid: MAE {g} m, 5 Hz: {at_5} m"
    );
    assert!(
        u > 2.0 * at_5,
        "50 Hz uniform (0.3 s horizon): MAE {u} m, 5 Hz: {at_5} m"
    );
    assert!(grid
        .rows
        .iter()
        .all(|r| r.command.iter().all(|f| f.is_finite() && f.abs() <= 800.0)));
}
