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
