//! Every derivative the mission's NLP gives the solver against central finite differences, on
//! the preset's path (its corners included), with and without a current. The cost Hessian is
//! exact for the energy and Gauss–Newton for the regularisation, so it is compared where the
//! regularisation's residuals vanish (on the centre line at the path's heading), and
//! everything else also at points moved off it.

use ocp::{check_derivatives, OcpProblem};
use plan::{guess, mission_nlp, Mission, PlanConfig};

/// The differences' relative step: small, since σ runs to 117 m and the regularisation is
/// strongly cubic in σ at the turns (truncation ∝ step²).
const STEP: f64 = 1e-7;

fn mission(current: [f64; 3]) -> Mission {
    let traj = trajectory::preset("blue-endeavour")
        .unwrap()
        .trajectory()
        .unwrap();
    Mission {
        geometry: trajectory::PathGeometry::from_trajectory(&traj).unwrap(),
        params: uuv::VehicleParams::rexrov2().unwrap(),
        current_world: current,
        time_budget_s: traj.duration(),
    }
}

/// Stage points of the starting guess, moved by `offset` × a fixed pattern.
fn points(
    nlp: &mpc::inspection::PathNlp,
    m: &Mission,
    stages: usize,
    offset: f64,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let model = uuv::Model::controller(&m.params).unwrap();
    let timing = guess::Timing::new(&m.geometry, 0.28, m.time_budget_s);
    let z = guess::kinematic(
        &m.geometry,
        &model,
        &timing,
        stages,
        m.time_budget_s,
        800.0,
        &m.current_world,
    );
    let mut xs = Vec::new();
    let mut us = Vec::new();
    for (k, zk) in z.iter().enumerate() {
        let nx = nlp.dims(k).nx;
        let mut zk = zk.clone();
        plan::solve::thrust_to_nlp_unit(&mut zk, nlp.thrust_unit());
        for (i, v) in zk.iter_mut().enumerate() {
            *v += offset * (((k * 31 + i * 17) % 13) as f64 / 13.0 - 0.5);
        }
        xs.push(zk[..nx].to_vec());
        us.push(zk[nx..].to_vec());
    }
    (xs, us)
}

fn check(current: [f64; 3]) {
    check_nlp(current, false, 1.0);
}

/// As [`check`], the horizon open-ended with the corridor from stage 3 (the speed row alone
/// at stages 1 and 2), a progress schedule to follow, the time budget's penalty and the
/// first-order heading point (the path follower's problem).
/// `thrust_unit`: the NLP's thrusts are f / this (N).
fn check_nlp(current: [f64; 3], follower: bool, thrust_unit: f64) {
    // In joules: the energy's gradient then sets each block's scale, against which the
    // differences' truncation error (the path's curvature makes the regularisation strongly
    // cubic in σ) is small.
    let config = PlanConfig::with_overrides(
        plan::config::PLAN_TOML,
        "plan.toml",
        &[
            "cost.objective_scale=1".into(),
            format!("solver.thrust_unit_n={thrust_unit}"),
        ],
    )
    .unwrap();
    let m = mission(current);
    let stages = 40;
    // stages of 0.2 s; the points spread over the whole path
    let nlp = mission_nlp(
        &config,
        &Mission {
            time_budget_s: 0.2 * stages as f64,
            ..m.clone()
        },
        stages,
    )
    .unwrap();
    let mut nlp = if follower {
        let mut nlp = nlp.open(3);
        nlp.bound_speed_from(1);
        nlp.set_heading_rule(mpc::inspection::corridor::HeadingPointRule::FirstOrder);
        let sigma = (0..=stages).map(|k| 10.0 + 0.05 * k as f64).collect();
        // the plan's positions: the path's, 0.2 m deeper and 0.1 m off in x and y
        let positions = (0..=stages)
            .map(|k| {
                let p = m.geometry.at(10.0 + 0.05 * k as f64).position;
                [p[0] + 0.1, p[1] - 0.1, p[2] - 0.2]
            })
            .collect();
        nlp.set_guidance(Some(mpc::inspection::Guidance {
            sigma,
            weight: 2000.0,
            positions,
            normals: (0..=stages)
                .map(|k| {
                    let a = 0.3 + 0.01 * k as f64;
                    [a.cos(), a.sin()]
                })
                .collect(),
            depth_weight: 500.0,
            lateral_weight: 300.0,
        }));
        nlp
    } else {
        nlp
    };
    let (xs, us) = points(&nlp, &m, stages, 0.0);
    if follower {
        // the time budget's penalty from stage 20 on, its hinge's corner at stage 30's σ: the
        // stages between short of it, those after past it
        let sigma_min = xs[30][mpc::inspection::path_nlp::SIGMA];
        nlp.set_deadline(Some(mpc::inspection::Deadline {
            from_stage: 20,
            sigma_min,
            weight: 10_000.0,
        }));
    }
    let on_line = check_derivatives(&nlp, &xs, &us, STEP).unwrap();
    println!("on the centre line: {on_line:?}");
    assert!(on_line.worst() < 1e-5, "on the centre line: {on_line:?}");
    let (xs, us) = points(&nlp, &m, stages, 0.1);
    let off = check_derivatives(&nlp, &xs, &us, STEP).unwrap();
    println!("off the centre line: {off:?}");
    let mut exact = off;
    exact.cost_hessian = 0.0; // Gauss–Newton off the line, by design
    assert!(exact.worst() < 1e-5, "off the centre line: {off:?}");
}

#[test]
fn derivatives_match_finite_differences_without_current() {
    check([0.0; 3]);
}

#[test]
fn derivatives_match_finite_differences_in_a_current() {
    check([0.3, 0.4, 0.0]);
}

#[test]
fn the_followers_open_horizon_guidance_and_deadline_match_finite_differences() {
    check_nlp([0.0; 3], true, 1.0);
}

#[test]
fn derivatives_match_finite_differences_with_the_thrusts_in_hundreds_of_newtons() {
    check_nlp([0.3, 0.4, 0.0], false, 100.0);
}
