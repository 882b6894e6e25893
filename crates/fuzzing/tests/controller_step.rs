//! `Controller::step` on random states, times and targets — near the reference, far from it,
//! absurdly large, non-finite — one after another, so that warm starts, failures and
//! Algorithm 5's reactions carry over between cases: the command is always finite and within
//! ±the hardware thrust limit, and a non-finite input is refused (status `rejected_input`).

use fuzzing::config;
use mpc::{Controller, ControllerConfig, Hold, StepStatus, Variant};
use proptest::prelude::*;
use proptest::test_runner::TestRunner;

/// A number: mostly of a vehicle's scale, sometimes absurd or not finite.
fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -10.0..10.0,
        2 => -1e6..1e6,
        1 => any::<f64>(),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
    ]
}

/// A state near the study's start, with each component sometimes replaced by [`value`].
fn state() -> impl Strategy<Value = [f64; 12]> {
    let start = [
        33.75, 0.0, -1.0, 0.0, 0.0, 1.57, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ];
    proptest::collection::vec(
        prop_oneof![4 => (-0.5..0.5f64).prop_map(Some), 1 => value().prop_map(|_| None)],
        12,
    )
    .prop_flat_map(move |choices| {
        let parts: Vec<BoxedStrategy<f64>> = choices
            .into_iter()
            .enumerate()
            .map(|(i, c)| match c {
                Some(d) => Just(start[i] + d).boxed(),
                None => value().boxed(),
            })
            .collect();
        parts.prop_map(|v| <[f64; 12]>::try_from(v).unwrap())
    })
}

/// The controller keeps its state from case to case (a shrunk failure is replayed on the state
/// the run left, so its report may differ from the first failing case).
fn check(controller: Controller, cases: u32) {
    let limit = controller.config().constraints.thrust_hardware_limit;
    let variant = controller.config().variant;
    let controller = std::cell::RefCell::new(controller);
    let mut runner = TestRunner::new(config(cases));
    let input = (state(), state(), value());
    let result = runner.run(&input, |(measured, target, t)| {
        let command = controller.borrow_mut().step(&measured, t, &Hold(target));
        for f in command.thrust {
            prop_assert!(
                f.is_finite() && f.abs() <= limit,
                "thrust {:?}",
                command.thrust
            );
        }
        let finite = measured.iter().chain(&target).all(|v| v.is_finite());
        if !finite {
            prop_assert_eq!(command.diagnostics.status, StepStatus::RejectedInput);
        }
        Ok(())
    });
    result.unwrap_or_else(|e| panic!("{variant}: {e}"));
}

#[test]
fn the_command_is_finite_and_bounded_for_any_state_and_target() {
    let params = uuv::VehicleParams::rexrov2().unwrap();
    let eo = Controller::new(ControllerConfig::paper(Variant::EoMpc1), &params).unwrap();
    check(eo, 48);
    // The per-stage preview and the study's zero-thrust fallback take other paths.
    let text = mpc::PAPER_CONFIGS[3].1;
    let overrides = [
        "reference.mode=preview".into(),
        "failure.fallback=zero".into(),
    ];
    let cfg = ControllerConfig::with_overrides(text, "eo-mpc3", &overrides).unwrap();
    check(Controller::new(cfg, &params).unwrap(), 48);
}
