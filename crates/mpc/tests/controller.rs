//! The controller: configuration, Algorithm 5, safe commands, and its derivatives checked.

use mpc::{CommandSource, Controller, ControllerConfig, Hold, MpcNlp, StepStatus, Variant};
use ocp::{check_derivatives, OcpProblem, Status};
use uuv::{Model, VehicleParams};

fn params() -> VehicleParams {
    VehicleParams::rexrov2().unwrap()
}

fn at_rest(x: f64, y: f64, z: f64, yaw: f64) -> [f64; 12] {
    let mut s = [0.0; 12];
    s[0] = x;
    s[1] = y;
    s[2] = z;
    s[5] = yaw;
    s
}

#[test]
fn paper_configs_load_and_hold_the_studys_values() {
    for v in Variant::ALL {
        let c = ControllerConfig::paper(v);
        assert_eq!(c.variant, v);
        assert_eq!(
            (c.horizon.prediction, c.horizon.control, c.horizon.substeps),
            (15, 5, 4)
        );
        assert_eq!(c.rate_hz, 5.0);
        assert_eq!(c.weights.q[0], 4.95e6);
        assert_eq!(c.weights.q[5], 4.4e6);
        assert_eq!(c.weights.r, [1.2; 6]);
        assert_eq!(
            (c.weights.gamma1, c.weights.gamma2, c.weights.gamma3),
            (2.0, 2.0, 0.2)
        );
        assert_eq!(c.constraints.thrust_bound, 800.0);
        assert_eq!(
            c.formulation().has_power_constraint(),
            matches!(v, Variant::EoMpc1 | Variant::EoMpc3)
        );
    }
}

#[test]
fn overrides_apply_and_bad_values_name_their_field() {
    let text = mpc::PAPER_CONFIGS[1].1;
    let c = ControllerConfig::with_overrides(
        text,
        "t",
        &["solver.tol=1e-6".into(), "reference.mode=preview".into()],
    )
    .unwrap();
    assert_eq!(c.solver.tol, 1e-6);
    assert_eq!(c.reference.mode, mpc::ReferenceMode::Preview);
    for (o, field) in [
        ("solver.tol=-1", "solver.tol"),
        ("rate_hz=0", "rate_hz"),
        ("horizon.control=20", "horizon.control"),
        ("constraints.thrust_bound=2000", "constraints.thrust_bound"),
        ("failure.relax_factor=0.9", "failure.relax_factor"),
        ("solver.stage_threads=3", "solver.stage_threads"),
    ] {
        let e = ControllerConfig::with_overrides(text, "t", &[o.into()]).unwrap_err();
        assert!(e.to_string().contains(field), "{o}: {e}");
    }
    let e =
        ControllerConfig::with_overrides(text, "t", &["solver.tolerance=1e-6".into()]).unwrap_err();
    assert!(
        e.to_string().contains("tolerance"),
        "unknown key named: {e}"
    );
    let e = ControllerConfig::with_overrides(text, "t", &["no-equals-sign".into()]).unwrap_err();
    assert!(e.to_string().contains("key=value"), "{e}");
}

#[test]
fn every_derivative_of_the_nlp_matches_finite_differences() {
    let model = Model::controller(&params()).unwrap();
    for v in Variant::ALL {
        let mut f = mpc::Formulation::paper(v);
        f.rate_reference = mpc::RateReference::Previous;
        f.terminal = mpc::Terminal::Hard;
        let mut nlp = MpcNlp::new(model.clone(), f).unwrap();
        nlp.set_initial_state(&at_rest(30.0, 5.0, -3.0, 1.7));
        nlp.set_constant_target(&at_rest(30.3, 5.2, -3.1, 1.75));
        nlp.set_previous_thrust(&[10.0, -20.0, 30.0, -40.0, 50.0, -60.0]);
        // A point away from rest, thrusts of both signs, small twists (smooth |·| near 0).
        let mut seed = 3u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let n = nlp.horizon();
        let mut xs = Vec::new();
        let mut us = Vec::new();
        for k in 0..=n {
            let d = nlp.dims(k);
            let mut x: Vec<f64> = (0..d.nx)
                .map(|i| {
                    if i < 12 {
                        [
                            30.0, 5.0, -3.0, 0.1, -0.2, 1.7, 0.3, 0.1, -0.05, 0.02, -0.03, 0.05,
                        ][i] + 0.1 * rnd()
                    } else {
                        300.0 * rnd()
                    }
                })
                .collect();
            x.truncate(d.nx);
            xs.push(x);
            us.push((0..d.nu).map(|_| 600.0 * rnd()).collect());
        }
        let rep = check_derivatives(&nlp, &xs, &us, 1e-6).unwrap();
        assert!(rep.worst() < 1e-6, "{v}: {rep:?}");
        // the one-call Jacobian+Hessian is the same computation as the separate calls
        assert!(rep.combined_dynamics < 1e-12, "{v}: {rep:?}");
    }
}

/// Algorithm 5: a target that cannot be reached under the hard terminal equality makes the
/// solves infeasible; the bounds relax by 5 % per failure up to the hardware limit, the
/// command comes from the previous plan (then zero) and stays within the limits, and the
/// original bounds come back after the next success.
#[test]
fn infeasible_solves_relax_the_bounds_and_recover() {
    let mut cfg = ControllerConfig::paper(Variant::CoMpc1);
    cfg.constraints.terminal = mpc::Terminal::Hard;
    let mut c = Controller::new(cfg, &params()).unwrap();
    let x = at_rest(30.0, 0.0, -5.0, std::f64::consts::FRAC_PI_2);
    // A reachable target first, so there is a plan to fall back on.
    let near = at_rest(30.0, 0.1, -5.0, std::f64::consts::FRAC_PI_2);
    let first = c.step(&x, 0.0, &Hold(near));
    assert_eq!(first.diagnostics.status, StepStatus::Solved);
    let far = at_rest(30.0, 25.0, -5.0, std::f64::consts::FRAC_PI_2);
    let mut bound = 800.0;
    for i in 1..=4 {
        let cmd = c.step(&x, 0.0, &Hold(far));
        let d = cmd.diagnostics;
        assert_eq!(d.status, StepStatus::Failed, "step {i}");
        assert_eq!(d.solver_status, Some(Status::LocallyInfeasible), "step {i}");
        assert_eq!(d.consecutive_failures, i);
        assert_eq!(d.source, CommandSource::PreviousPlan(i));
        bound *= 1.05;
        assert!(
            (d.thrust_bound - bound).abs() < 1e-9,
            "step {i}: bound {} vs {bound}",
            d.thrust_bound
        );
        assert!(d.bounds_relaxed);
        assert!(cmd
            .thrust
            .iter()
            .all(|f| f.is_finite() && f.abs() <= 1540.0));
    }
    let cmd = c.step(&x, 0.0, &Hold(near));
    assert_eq!(cmd.diagnostics.status, StepStatus::Solved);
    assert!(
        cmd.diagnostics.bounds_relaxed,
        "this solve still had the relaxed bounds"
    );
    let cmd = c.step(&x, 0.0, &Hold(near));
    assert_eq!(
        cmd.diagnostics.thrust_bound, 800.0,
        "restored after the success"
    );
    assert!(!cmd.diagnostics.bounds_relaxed);
}

#[test]
fn non_finite_input_is_rejected_and_never_reaches_the_solver() {
    let mut c = Controller::new(ControllerConfig::paper(Variant::EoMpc1), &params()).unwrap();
    let x = at_rest(30.0, 0.0, -5.0, 0.0);
    let ok = c.step(&x, 0.0, &Hold(at_rest(30.2, 0.0, -5.0, 0.0)));
    assert_eq!(ok.diagnostics.status, StepStatus::Solved);
    let mut bad = x;
    bad[7] = f64::NAN;
    let cmd = c.step(&bad, 0.0, &Hold(at_rest(30.2, 0.0, -5.0, 0.0)));
    assert_eq!(cmd.diagnostics.status, StepStatus::RejectedInput);
    assert_eq!(cmd.diagnostics.solver_status, None);
    assert!(cmd.thrust.iter().all(|f| f.is_finite() && f.abs() <= 800.0));
    let cmd = c.step(&x, 0.0, &Hold([f64::INFINITY; 12]));
    assert_eq!(cmd.diagnostics.status, StepStatus::RejectedInput);
    // After the plan is used up, zero thrust.
    for _ in 0..20 {
        let cmd = c.step(&bad, 0.0, &Hold(at_rest(30.2, 0.0, -5.0, 0.0)));
        assert!(cmd.thrust.iter().all(|f| f.is_finite() && f.abs() <= 800.0));
    }
    let cmd = c.step(&bad, 0.0, &Hold(at_rest(30.2, 0.0, -5.0, 0.0)));
    assert_eq!(cmd.diagnostics.source, CommandSource::Zero);
    assert_eq!(cmd.thrust, [0.0; 6]);
}
