//! The Rust controller model reproduces the CasADi reference (`fixtures/ipopt-reference.json`,
//! a copy of `shared/fixtures` kept in the repository so CI has it; its model_checks).

mod common;

use uuv::{interval, Model, VehicleParams};

fn array<const N: usize>(v: &serde_json::Value) -> [f64; N] {
    let a = v.as_array().expect("array");
    assert_eq!(a.len(), N);
    core::array::from_fn(|i| a[i].as_f64().expect("number"))
}

fn model_checks() -> Vec<serde_json::Value> {
    let text = include_str!("../../../fixtures/ipopt-reference.json");
    let json: serde_json::Value = serde_json::from_str(text).expect("fixture JSON");
    let checks = json["model_checks"]
        .as_array()
        .expect("model_checks")
        .clone();
    assert_eq!(checks.len(), 8);
    checks
}

#[test]
fn state_derivative_matches_casadi() {
    let model = Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap();
    let mut worst = 0.0f64;
    for (n, check) in model_checks().iter().enumerate() {
        let x: [f64; 12] = array(&check["x"]);
        let u: [f64; 6] = array(&check["u"]);
        let expected: [f64; 12] = array(&check["xdot"]);
        let got = model.state_derivative(&x, &u, &[0.0; 3]);
        for i in 0..12 {
            worst = worst.max((got[i] - expected[i]).abs() / expected[i].abs().max(1e-3));
            common::assert_close(
                &format!("check {n} xdot[{i}]"),
                got[i],
                expected[i],
                1e-9,
                1e-3,
            );
        }
    }
    eprintln!("worst relative xdot error {worst:e}");
}

#[test]
fn rk4_interval_matches_casadi() {
    let model = Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap();
    for (n, check) in model_checks().iter().enumerate() {
        let x: [f64; 12] = array(&check["x"]);
        let u: [f64; 6] = array(&check["u"]);
        let expected: [f64; 12] = array(&check["F_rk4"]);
        let got = interval(&model, &x, &u, 0.2, 4);
        for i in 0..12 {
            common::assert_close(
                &format!("check {n} F[{i}]"),
                got[i],
                expected[i],
                1e-9,
                1e-3,
            );
        }
    }
}

#[test]
fn fast_state_derivative_matches_casadi() {
    let model = Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap();
    assert!(model.has_analytic_derivatives());
    for (n, check) in model_checks().iter().enumerate() {
        let x: [f64; 12] = array(&check["x"]);
        let u: [f64; 6] = array(&check["u"]);
        let expected: [f64; 12] = array(&check["xdot"]);
        let got = model.state_derivative_fast(&x, &u);
        for i in 0..12 {
            common::assert_close(
                &format!("check {n} xdot[{i}]"),
                got[i],
                expected[i],
                1e-9,
                1e-3,
            );
        }
    }
}
