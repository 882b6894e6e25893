//! What several closed-loop tests build the same way.

use mpc::{Controller, ControllerConfig, Variant};
use uuv::VehicleParams;

/// The study's controller `variant` with `--set`-style overrides.
pub fn controller(variant: Variant, overrides: &[&str]) -> Controller {
    let text = mpc::PAPER_CONFIGS
        .iter()
        .find(|(x, _)| *x == variant)
        .unwrap()
        .1;
    let ov: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let cfg = ControllerConfig::with_overrides(text, "test", &ov).unwrap();
    Controller::new(cfg, &VehicleParams::rexrov2().unwrap()).unwrap()
}

/// `controller` in closed loop on the plant through `scenario`.
pub fn run_controller(
    controller: Controller,
    scenario: &sim::scenario::Scenario,
) -> sim::closed_loop::Log {
    let world = sim::closed_loop::World::new(scenario).unwrap();
    let mut policy = sim::closed_loop::Policy::Mpc(Box::new(controller));
    sim::closed_loop::run(
        &mut policy,
        &world,
        &VehicleParams::rexrov2().unwrap(),
        &mut |_, _| {},
    )
    .unwrap()
}
