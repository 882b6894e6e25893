//! The warm start on a non-uniform grid: after one control period the old solution is
//! interpolated at the new nodes (the later stages moved by Δt/h of a stage), not shifted by
//! a whole stage. Checked against the converged solution of the next step: the interpolated
//! guess is much closer to it than the plain shift.

use mpc::{ControllerConfig, MpcSolver, Variant, WarmStart};
use uuv::{Model, VehicleParams, NX};

fn solver() -> (MpcSolver, Model) {
    let text = mpc::PAPER_CONFIGS
        .iter()
        .find(|(x, _)| *x == Variant::CoMpc1)
        .unwrap()
        .1;
    let ov: Vec<String> = ["rate_hz=50", "horizon.stage_s=0.2", "horizon.prediction=16"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let cfg = ControllerConfig::with_overrides(text, "test", &ov).unwrap();
    let model = Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap();
    let s = MpcSolver::new(model.clone(), cfg.formulation(), cfg.settings()).unwrap();
    (s, model)
}

fn states(s: &MpcSolver, n: usize) -> Vec<[f64; NX]> {
    (0..=n).map(|k| s.predicted_state(k)).collect()
}

fn distance(a: &[[f64; NX]], b: &[[f64; NX]]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (0..3).map(|i| (x[i] - y[i]).powi(2)).sum::<f64>())
        .sum::<f64>()
        .sqrt()
}

#[test]
fn the_interpolated_warm_start_lands_near_the_next_solution() {
    let (mut s, model) = solver();
    let n = s.nlp().formulation().prediction_horizon;
    let dt = s.nlp().formulation().interval;
    let mut x0 = [0.0; NX];
    x0[2] = -5.0;
    let mut target = x0;
    target[0] = 1.5; // 1.5 m ahead: the plan moves over the horizon
    s.nlp_mut().set_initial_state(&x0);
    s.nlp_mut().set_constant_target(&target);
    assert!(s.solve(WarmStart::Cold).status.is_success());
    // one control period on the model with the first thrust: the plan's node 1
    let x1 = uuv::interval(&model, &x0, &s.thrust(0), dt, 4);
    let mut interpolated = s.clone();
    interpolated.solver_mut().shift_stages_by(dt / 0.2);
    let mut shifted = s.clone();
    shifted.solver_mut().shift_stages();
    let mut next = s.clone();
    next.nlp_mut().set_initial_state(&x1);
    assert!(next.solve(WarmStart::Cold).status.is_success());
    let truth = states(&next, n);
    let (di, ds) = (
        distance(&states(&interpolated, n), &truth),
        distance(&states(&shifted, n), &truth),
    );
    assert!(
        di < 0.2 * ds,
        "interpolated guess {di} m from the next solution, shifted {ds} m"
    );
}
