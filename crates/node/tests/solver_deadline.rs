//! The node's law counts the solves that reached their deadline (`solver.max_time_ms`), for
//! the diagnostics' `solver_deadlines_missed`: with a deadline no solve can meet, every cycle
//! counts; with none, no cycle does.

use mpc::{Controller, ControllerConfig, Hold, Variant};
use node::{ControlLaw, MpcLaw};

fn law(overrides: &[&str]) -> MpcLaw {
    let base = ControllerConfig::paper(Variant::EoMpc1);
    let text = toml::to_string(&base).unwrap();
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let config = ControllerConfig::with_overrides(&text, "test", &overrides).unwrap();
    MpcLaw::new(Controller::new(config, &uuv::VehicleParams::rexrov2().unwrap()).unwrap())
}

fn missed_after(law: &mut MpcLaw, cycles: usize) -> u64 {
    let mut target = [0.0; 12];
    target[0] = 1.0;
    target[2] = -5.0;
    let reference = Hold(target);
    let mut state = [0.0; 12];
    state[2] = -5.0;
    let mut last = 0;
    for k in 0..cycles {
        last = law
            .step(&state, 0.2 * k as f64, &reference)
            .solver_deadlines_missed;
    }
    last
}

#[test]
fn every_solve_past_its_deadline_is_counted() {
    assert_eq!(missed_after(&mut law(&["solver.max_time_ms=0.001"]), 3), 3);
    assert_eq!(missed_after(&mut law(&["solver.max_time_ms=inf"]), 3), 0);
}
