//! EO-PF in closed loop against the plant on a short L-shaped path: it covers the path inside
//! the corridor, under the speed cap and the roll/pitch limit (measured from the log,
//! independently of the follower's own progress), every command is finite and within the
//! bound, a non-finite measurement is never solved on and one past the attitude limit is.

use mpc::path_follower::EO_PF_TOML;
use mpc::{CommandSource, PathFollower, PathFollowerConfig, StepStatus};
use sim::experiment::{run_one, ControllerSpec, FollowerSpec, RunSpec};
use sim::scenario::{ReferenceSpec, Scenario};
use uuv::VehicleParams;

/// A waypoint file's text through `points` at the study's 0.28 m/s.
fn waypoints(points: &[[f64; 3]]) -> String {
    let mut text = String::from("inertial_frame_id: world\nwaypoints:\n");
    for [x, y, z] in points {
        text += &format!("- point: [{x:?}, {y:?}, {z:?}]\n  max_forward_speed: 0.28\n");
    }
    text
}

/// The L path: 5 m along x, then 3 m along y, 5 m deep.
const L_PATH: [[f64; 3]; 3] = [[0.0, 0.0, -5.0], [5.0, 0.0, -5.0], [5.0, 3.0, -5.0]];

fn config() -> PathFollowerConfig {
    PathFollowerConfig::with_overrides(EO_PF_TOML, "eo-pf.toml", &[]).unwrap()
}

/// The L path as a file of its own for each test (`name`): the tests run in parallel.
fn path_file(name: &str) -> std::path::PathBuf {
    waypoint_file(name, &waypoints(&L_PATH))
}

/// `waypoints` as a file of this test's own (`name`).
fn waypoint_file(name: &str, waypoints: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("eompc-pf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("{name}.yaml"));
    std::fs::write(&file, waypoints).unwrap();
    file
}

#[test]
fn eo_pf_covers_a_short_path_inside_the_limits() {
    let mut scenario = Scenario::new(ReferenceSpec::Waypoints(path_file("covers")));
    scenario.duration_s = Some(60.0);
    let spec = RunSpec {
        name: "eo-pf".into(),
        controller: ControllerSpec::PathFollower(Box::new(FollowerSpec {
            config: config(),
            plan: None,
        })),
        scenario,
    };
    let result = run_one(&spec, &VehicleParams::rexrov2().unwrap(), &mut |_, _| {}).unwrap();
    let m = &result.metrics;
    let p = m.path.as_ref().expect("path metrics");
    assert!(p.completed, "{p:?}");
    // the path (7.46 m: the corner is blended) to within 0.1 m of its end at ≤ 0.28 m/s + 2 %
    let shortest = (p.path_length_m - 0.1) / (0.28 * 1.02);
    assert!(
        p.completion_time_s > shortest && p.completion_time_s < 45.0,
        "{p:?}"
    );
    assert!(p.cross_track_max_m < 0.5, "{p:?}");
    assert!(p.ground_speed_max_mps < 0.28 * 1.02, "{p:?}");
    assert!(m.max_abs_roll_deg.max(m.max_abs_pitch_deg) < 15.0, "{m:?}");
    assert_eq!((m.nonfinite_commands, m.failures), (0, 0), "{m:?}");
    assert!(m.max_abs_command_n <= 800.0, "{m:?}");
}

/// The path of the waypoint file `file`.
fn geometry_of(file: &std::path::Path) -> trajectory::PathGeometry {
    let reference = ReferenceSpec::Waypoints(file.to_path_buf()).load().unwrap();
    trajectory::PathGeometry::from_trajectory(reference.trajectory().unwrap()).unwrap()
}

/// EO-PF on the L path (its file named `name`) after a solved first step at rest at its start,
/// and that state.
fn solved_at_the_start(name: &str) -> (PathFollower, [f64; 12]) {
    let geometry = geometry_of(&path_file(name));
    let mut f =
        PathFollower::new(config(), &VehicleParams::rexrov2().unwrap(), geometry, None).unwrap();
    let mut x = [0.0; 12];
    x[2] = -5.0;
    assert_eq!(f.step(&x, 0.0).diagnostics.status, StepStatus::Solved);
    (f, x)
}

/// A measured state past the roll/pitch limit (the plant pitched to 15.4° in the preset's
/// turns in a 0.9 m/s current): x_0 is the measurement, unbounded, so the solve goes on;
/// bounded like the other stages, x_0 = x̂ had no solution and the solve failed.
#[test]
fn a_vehicle_pitched_past_the_limit_is_still_solved_on() {
    let (mut f, x) = solved_at_the_start("pitched");
    for (step, (i, angle)) in [(4, 15.5f64), (3, -15.5)].into_iter().enumerate() {
        let mut tilted = x;
        tilted[i] = angle.to_radians();
        let c = f.step(&tilted, 0.2 * (step + 1) as f64);
        assert_eq!(
            c.diagnostics.status,
            StepStatus::Solved,
            "{i}: {:?}",
            c.diagnostics
        );
        assert!(!c.diagnostics.bounds_relaxed, "{i}");
        assert!(c.thrust.iter().all(|v| v.is_finite() && v.abs() <= 800.0));
    }
}

#[test]
fn a_non_finite_measurement_is_not_solved_on() {
    let (mut f, mut x) = solved_at_the_start("non-finite");
    x[7] = f64::NAN;
    let bad = f.step(&x, 0.2);
    assert_eq!(bad.diagnostics.status, StepStatus::RejectedInput);
    assert_eq!(bad.diagnostics.source, CommandSource::PreviousPlan(1));
    assert!(bad.thrust.iter().all(|v| v.is_finite() && v.abs() <= 800.0));
}

#[test]
fn bad_follower_settings_are_named() {
    for (set, field) in [
        ("horizon.stages=1", "horizon.stages"),
        (
            "horizon.first_corridor_stage=0",
            "horizon.first_corridor_stage",
        ),
        ("horizon.first_speed_stage=0", "horizon.first_speed_stage"),
        ("guidance.weight_w_per_m2=-1", "guidance.weight_w_per_m2"),
        ("guidance.deadline_w_per_m=-1", "guidance.deadline_w_per_m"),
        ("cost.thrust_eps_n=0", "cost.thrust_eps_n"),
        ("inspection.cross_track_m=nan", "inspection.cross_track_m"),
        (
            "model.current_world_mps=[0.0, 1e9, 0.0]",
            "model.current_world_mps",
        ),
        ("model.estimated_current=true", "model.estimated_current"),
        (
            "horizon.heading_margin_deg=-1",
            "horizon.heading_margin_deg",
        ),
        (
            "horizon.roll_pitch_margin_deg=-1",
            "horizon.roll_pitch_margin_deg",
        ),
        ("guidance.finish_early_s=-1", "guidance.finish_early_s"),
    ] {
        let e = PathFollowerConfig::with_overrides(EO_PF_TOML, "eo-pf.toml", &[set.into()])
            .expect_err(set)
            .to_string();
        assert!(e.contains(field), "{set}: {e}");
    }
}

/// A tolerance looser than the solver's default acceptable one (1e-6) is taken, not refused
/// for a setting the follower's file does not have.
#[test]
fn a_looser_solver_tolerance_is_accepted() {
    for tol in ["1e-4", "1e-3"] {
        let config = PathFollowerConfig::with_overrides(
            EO_PF_TOML,
            "eo-pf.toml",
            &[format!("solver.tol={tol}")],
        )
        .unwrap();
        let geometry = geometry_of(&path_file(&format!("tol-{tol}")));
        let follower =
            PathFollower::new(config, &VehicleParams::rexrov2().unwrap(), geometry, None);
        assert!(follower.is_ok(), "tol {tol}: {:?}", follower.err());
    }
}

/// A sharp corner (0.23 m blend) with the vehicle 0.95 of its radius inside it, at rest on the
/// path's heading there: the inside-of-a-turn row (r/2) cannot be met within the horizon's
/// first stages (at 0.7 r it can, and the solve needs no relaxing), so the follower solves
/// again with the projection rows relaxed and says so, instead of failing.
#[test]
fn a_vehicle_inside_a_sharp_corner_gets_a_relaxed_solve_not_a_failure() {
    let corner = waypoints(&[
        [0.0, 0.0, -5.0],
        [1.5, 0.0, -5.0],
        [1.5, 0.6, -5.0],
        [1.5, 4.0, -5.0],
    ]);
    let geometry = geometry_of(&waypoint_file("corner", &corner));
    // the corner: the largest horizontal curvature
    let sigma = (0..400)
        .map(|i| i as f64 * 0.01)
        .max_by(|a, b| {
            let k = |s: f64| {
                let c = geometry.at(s).curvature;
                c[0].hypot(c[1])
            };
            k(*a).total_cmp(&k(*b))
        })
        .unwrap();
    let at = geometry.at(sigma);
    let c = at.curvature;
    let kappa = c[0].hypot(c[1]);
    assert!(1.0 / kappa < 0.3, "the corner's radius {}", 1.0 / kappa);
    let mut x = [0.0; 12];
    for i in 0..3 {
        x[i] = at.position[i] + 0.95 * c[i] / (kappa * kappa);
    }
    x[5] = at.yaw;
    let mut f =
        PathFollower::new(config(), &VehicleParams::rexrov2().unwrap(), geometry, None).unwrap();
    let command = f.step(&x, sigma / 0.28 + 2.5);
    let d = &command.diagnostics;
    assert_eq!(d.status, StepStatus::Solved, "{d:?}");
    assert!(d.bounds_relaxed, "{d:?}");
    assert!(command
        .thrust
        .iter()
        .all(|v| v.is_finite() && v.abs() <= 800.0));
}

/// With the estimator's current in its model EO-PF covers the L path across a 0.5 m/s current
/// inside the corridor, under the speed cap's tolerance, every solve succeeding.
#[test]
fn with_the_estimated_current_in_its_model_eo_pf_covers_the_path_in_a_current() {
    let mut scenario = Scenario::new(ReferenceSpec::Waypoints(path_file("estimated-current")));
    scenario.duration_s = Some(60.0);
    scenario.current = sim::scenario::CurrentSpec {
        speed_mps: 0.5,
        direction_deg: 90.0,
        turn: None,
    };
    let config = PathFollowerConfig::with_overrides(
        EO_PF_TOML,
        "eo-pf.toml",
        &[
            "estimator.enabled=true".into(),
            "model.estimated_current=true".into(),
        ],
    )
    .unwrap();
    let spec = RunSpec {
        name: "eo-pf-estimated-current".into(),
        controller: ControllerSpec::PathFollower(Box::new(FollowerSpec { config, plan: None })),
        scenario,
    };
    let result = run_one(&spec, &VehicleParams::rexrov2().unwrap(), &mut |_, _| {}).unwrap();
    let m = &result.metrics;
    let p = m.path.as_ref().expect("path metrics");
    assert!(p.completed, "{p:?}");
    assert!(p.cross_track_max_m < 0.5, "{p:?}");
    assert!(p.ground_speed_max_mps < 0.30, "{p:?}");
    assert_eq!((m.nonfinite_commands, m.failures), (0, 0), "{m:?}");
    assert!(m.max_abs_command_n <= 800.0, "{m:?}");
}

/// The L path's last leg straight into a 0.9 m/s current: holding the last metres against it
/// costs kilowatts, so the schedule's quadratic pull, fading near the path's end, leaves the
/// vehicle short of it for good; the time budget's penalty (linear in the shortfall) takes it
/// to the end, inside the corridor, every command finite and within the bound.
#[test]
fn against_a_strong_current_the_time_budgets_penalty_takes_eo_pf_to_the_paths_end() {
    // the penalty's weight: none, or the default's
    let run = |deadline: Option<f64>| {
        let mut scenario = Scenario::new(ReferenceSpec::Waypoints(path_file(&format!(
            "deadline-{deadline:?}"
        ))));
        scenario.duration_s = Some(45.0);
        scenario.current = sim::scenario::CurrentSpec {
            speed_mps: 0.9,
            direction_deg: 270.0,
            turn: None,
        };
        let mut overrides = vec!["model.current_world_mps=[0.0, -0.9, 0.0]".to_string()];
        overrides.extend(deadline.map(|w| format!("guidance.deadline_w_per_m={w}")));
        let config =
            PathFollowerConfig::with_overrides(EO_PF_TOML, "eo-pf.toml", &overrides).unwrap();
        let spec = RunSpec {
            name: "eo-pf-deadline".into(),
            controller: ControllerSpec::PathFollower(Box::new(FollowerSpec { config, plan: None })),
            scenario,
        };
        run_one(&spec, &VehicleParams::rexrov2().unwrap(), &mut |_, _| {})
            .unwrap()
            .metrics
    };
    assert!(config().guidance.deadline_w_per_m > 0.0);
    let without = run(Some(0.0));
    let p = without.path.as_ref().expect("path metrics");
    assert!(!p.completed, "the pull alone covered it: {p:?}");
    let with = run(None);
    let p = with.path.as_ref().expect("path metrics");
    assert!(p.completed && p.completion_time_s < 40.0, "{p:?}");
    assert!(p.cross_track_max_m < 0.5, "{p:?}");
    assert_eq!(with.nonfinite_commands, 0, "{with:?}");
    assert!(with.max_abs_command_n <= 800.0, "{with:?}");
}

/// A 40 s plan along the path of `file` at 0.2 m/s (then holding its end), `below` m under the
/// path and `left` m to its left, heading on the path's.
fn plan_at_0_2_mps(file: &std::path::Path, below: f64, left: f64) -> mpc::inspection::Plan {
    let geometry = geometry_of(file);
    let (h, stages) = (0.2, 200);
    let mut plan = mpc::inspection::Plan {
        t: Vec::new(),
        sigma: Vec::new(),
        states: Vec::new(),
        thrust: Vec::new(),
        power_w: Vec::new(),
    };
    for k in 0..=stages {
        let t = k as f64 * h;
        let sigma = (0.2 * t).min(geometry.length());
        let at = geometry.at(sigma);
        let mut state = [0.0; 12];
        state[..3].copy_from_slice(&at.position);
        state[2] -= below;
        let [nx, ny] = at.horizontal_normal();
        state[0] += left * nx;
        state[1] += left * ny;
        state[5] = at.yaw;
        plan.t.push(t);
        plan.sigma.push(sigma);
        plan.states.push(state);
        if k < stages {
            plan.thrust.push([0.0; 6]);
            plan.power_w.push(0.0);
        }
    }
    plan
}

/// EO-PF (the defaults with `overrides`) guided by `plan` along the path of `file` for
/// `duration_s`.
fn guided_run(
    file: &std::path::Path,
    plan: &mpc::inspection::Plan,
    overrides: &[String],
    duration_s: f64,
) -> sim::experiment::RunResult {
    let mut scenario = Scenario::new(ReferenceSpec::Waypoints(file.to_path_buf()));
    scenario.duration_s = Some(duration_s);
    let config = PathFollowerConfig::with_overrides(EO_PF_TOML, "eo-pf.toml", overrides).unwrap();
    let spec = RunSpec {
        name: "eo-pf-guided".into(),
        controller: ControllerSpec::PathFollower(Box::new(FollowerSpec {
            config,
            plan: Some(plan.clone()),
        })),
        scenario,
    };
    run_one(&spec, &VehicleParams::rexrov2().unwrap(), &mut |_, _| {}).unwrap()
}

/// `guidance.finish_early_s` compresses the plan's schedule: 4 s early on a 40 s plan, the L path
/// is covered about 10 % sooner than on the plan's own schedule.
#[test]
fn finishing_early_compresses_the_plans_schedule() {
    let file = path_file("early");
    let plan = plan_at_0_2_mps(&file, 0.0, 0.0);
    let covered_at = |early: f64| {
        let set = format!("guidance.finish_early_s={early}");
        let result = guided_run(&file, &plan, &[set], 45.0);
        let p = result.metrics.path.clone().expect("path metrics");
        assert!(p.completed && p.cross_track_max_m < 0.5, "{p:?}");
        p.completion_time_s
    };
    // a margin the plan cannot give is refused, naming the field
    let geometry = geometry_of(&file);
    let too_early = PathFollowerConfig::with_overrides(
        EO_PF_TOML,
        "eo-pf.toml",
        &["guidance.finish_early_s=40".into()],
    )
    .unwrap();
    let e = PathFollower::new(
        too_early,
        &VehicleParams::rexrov2().unwrap(),
        geometry,
        Some(plan.clone()),
    )
    .err()
    .expect("refused")
    .to_string();
    assert!(e.contains("guidance.finish_early_s"), "{e}");
    let (plain, early) = (covered_at(0.0), covered_at(4.0));
    // the schedule runs 40/36 as fast: a point of it is due 10 % sooner; the vehicle, lagging a
    // faster schedule a little more, gains at least 60 % of that and never more
    let due_sooner = 0.1 * plain;
    assert!(
        plain - early > 0.6 * due_sooner && plain - early < 1.1 * due_sooner,
        "covered at {plain} s on the plan's schedule, {early} s on the compressed one"
    );
}

/// `measure` of the states from t = 10 s on of EO-PF guided by `plan` along `file` for 30 s,
/// with the defaults (which must weigh `field`) and with `field` = 0; both keep the corridor
/// and send finite commands.
fn pulled_and_free(
    file: &std::path::Path,
    plan: &mpc::inspection::Plan,
    field: &str,
    measure: impl Fn(&[&[f64; 12]]) -> f64,
) -> (f64, f64) {
    let run = |overrides: &[String]| {
        let result = guided_run(file, plan, overrides, 30.0);
        let p = result.metrics.path.clone().expect("path metrics");
        assert!(p.cross_track_max_m < 0.5, "{p:?}");
        assert_eq!(result.metrics.nonfinite_commands, 0);
        let states: Vec<_> = result
            .log
            .rows
            .iter()
            .filter(|r| r.t >= 10.0)
            .map(|r| &r.state)
            .collect();
        measure(&states)
    };
    (run(&[]), run(&[format!("guidance.{field}=0")]))
}

/// Guided by a plan that runs 0.3 m below the level L path (inside the corridor), EO-PF is
/// drawn to the plan's depth by `guidance.depth_weight_w_per_m2`; without it, only to the
/// plan's progress, it keeps nearer the path's depth.
#[test]
fn the_depth_pull_takes_eo_pf_to_the_plans_depth() {
    let file = path_file("depth");
    let plan = plan_at_0_2_mps(&file, 0.3, 0.0);
    assert!(config().guidance.depth_weight_w_per_m2 > 0.0);
    // mean distance to the plan's depth
    let (pulled, free) = pulled_and_free(&file, &plan, "depth_weight_w_per_m2", |states| {
        states.iter().map(|x| (x[2] + 5.3).abs()).sum::<f64>() / states.len() as f64
    });
    assert!(
        pulled < 0.1 && pulled < 0.5 * free,
        "{pulled} m against {free} m"
    );
}

/// Guided by a plan that runs 0.3 m to the left of the level L path (inside the corridor),
/// EO-PF is drawn to the plan's line by `guidance.lateral_weight_w_per_m2`; without it it keeps
/// nearer the path. The offset is measured from the log at the vehicle's own projection.
#[test]
fn the_lateral_pull_takes_eo_pf_to_the_plans_line() {
    let file = path_file("lateral");
    let geometry = geometry_of(&file);
    let plan = plan_at_0_2_mps(&file, 0.0, 0.3);
    assert!(config().guidance.lateral_weight_w_per_m2 > 0.0);
    // mean offset to the path's left
    let (pulled, free) = pulled_and_free(&file, &plan, "lateral_weight_w_per_m2", |states| {
        let mut sigma = 0.0;
        let offsets = states.iter().map(|x| {
            let p = [x[0], x[1], x[2]];
            sigma = geometry.project_horizontal(&p, sigma, 2.0).max(sigma);
            let at = geometry.at(sigma);
            let [nx, ny] = at.horizontal_normal();
            (p[0] - at.position[0]) * nx + (p[1] - at.position[1]) * ny
        });
        offsets.sum::<f64>() / states.len() as f64
    });
    assert!(
        pulled > 0.2 && free.abs() < 0.5 * pulled,
        "{pulled} m left of the path against {free} m"
    );
}
