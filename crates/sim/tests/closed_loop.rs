//! The closed loop: each controller converges onto a straight line, the idle vehicle rises,
//! the power-constrained controllers never plan beyond their bounds, and the metrics are
//! right on hand-made logs.

use mpc::{Controller, ControllerConfig, StepStatus, Variant};
use sim::closed_loop::{mean_absolute_error, run, EndState, Log, LogRow, Metrics, Policy, World};
use sim::scenario::{Reference, ReferenceSpec, Scenario};
use trajectory::{TimeLaw, Trajectory, TrajectoryOptions, WaypointSet};
use uuv::VehicleParams;

/// A straight line along +x at depth 5 m, 0.2 m/s.
fn straight_line_trajectory() -> Trajectory {
    let set = WaypointSet::from_points(&[[20.0, 0.0, -5.0], [40.0, 0.0, -5.0]], 0.2).unwrap();
    let opts = TrajectoryOptions {
        time_law: TimeLaw::ArcLength,
        ramp_s: 2.0,
        ..TrajectoryOptions::default()
    };
    Trajectory::new(&set, &opts).unwrap()
}

/// `scenario` along the straight line (built in code, so the scenario only names it).
fn on_the_line(scenario: &Scenario) -> World {
    World::with_reference(
        scenario,
        Reference::Trajectory(Box::new(straight_line_trajectory())),
    )
}

fn base(duration_s: f64) -> Scenario {
    let mut s = Scenario::new(ReferenceSpec::Preset("a straight line, in code".into()));
    s.duration_s = Some(duration_s);
    s
}

fn controller(v: Variant, overrides: &[&str]) -> Controller {
    let text = mpc::PAPER_CONFIGS.iter().find(|(x, _)| *x == v).unwrap().1;
    let ov: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let cfg = ControllerConfig::with_overrides(text, "test", &ov).unwrap();
    Controller::new(cfg, &VehicleParams::rexrov2().unwrap()).unwrap()
}

/// Start 0.5 m to the side of the line and 0.3 m deep, at rest. With the per-stage preview
/// the reference is a motion the vehicle can fly, so the only lasting error is the plant's
/// difference from the controller's model (full added mass, rotor lag): the loop must take
/// out at least 95 % of the start offset (error < 2.5 cm) and hold the heading within 0.5°
/// (ψ carries 80 times the weight of roll and pitch, which settle where their small weight
/// balances the thrust it would take to level them, about 1° of pitch at 0.2 m/s).
#[test]
fn each_variant_converges_onto_a_straight_line() {
    let traj = straight_line_trajectory();
    let params = VehicleParams::rexrov2().unwrap();
    for v in Variant::ALL {
        // EO-MPC2/3 against the previous command: against zero they cannot hold the buoyancy
        // (SPEC §6a) and float a few centimetres high, by design of the paper's cost.
        let mut c = controller(
            v,
            &[
                "reference.mode=\"preview\"",
                "reference.rate_reference=\"previous\"",
            ],
        );
        let p = traj.reference(0.0).state;
        let mut scenario = base(40.0);
        scenario.start = Some([p[0], p[1] + 0.5, p[2] - 0.3]);
        let mut policy = Policy::Mpc(Box::new(c.clone()));
        let out = run(
            &mut policy,
            &on_the_line(&scenario),
            &params,
            &mut |_, _| {},
        )
        .unwrap();
        let tail = &out.rows[out.rows.len() - 25..];
        let worst = tail.iter().map(|r| r.position_error_m).fold(0.0, f64::max);
        let yaw = tail
            .iter()
            .map(|r| {
                sim::closed_loop::angle_difference(r.reference[5], r.state[5])
                    .abs()
                    .to_degrees()
            })
            .fold(0.0, f64::max);
        assert!(
            worst < 0.025,
            "{v}: position error {worst} m in the last 5 s"
        );
        assert!(yaw < 0.5, "{v}: heading error {yaw}° in the last 5 s");
        assert_eq!(Metrics::of(&out).failures, 0, "{v}");
        assert!(out
            .rows
            .iter()
            .all(|r| r.command.iter().all(|f| f.is_finite() && f.abs() <= 800.0)));
        c.reset();
    }
}

#[test]
fn the_idle_vehicle_rises() {
    let params = VehicleParams::rexrov2().unwrap();
    let out = run(
        &mut Policy::Idle,
        &on_the_line(&base(10.0)),
        &params,
        &mut |_, _| {},
    )
    .unwrap();
    let metrics = Metrics::of(&out);
    // Net buoyancy 270 N accelerates M₃₃ ≈ 5500 kg towards the 0.23 m/s terminal speed: it
    // rises by more than a metre in 10 s and is close to that speed by then.
    let z0 = out.rows[0].state[2];
    let z1 = metrics.final_state[2];
    assert!(z1 > z0 + 1.0, "rose from {z0} to {z1}");
    assert!(
        metrics.final_velocity_world[2] > 0.2,
        "{:?}",
        metrics.final_velocity_world
    );
    assert_eq!(metrics.energy_wh, 0.0);
    assert_eq!(metrics.highest_z_m, z1, "it is highest at the end");
}

/// A 3 m start offset in a 0.9 m/s cross current makes large errors, so the power bound
/// binds; EO-MPC1 and EO-MPC3 must never plan beyond ±500 W when they report a solution,
/// while CO-MPC1 (no such constraint) does.
#[test]
fn power_constrained_variants_never_plan_beyond_the_bound() {
    let p = straight_line_trajectory().reference(0.0).state;
    let params = VehicleParams::rexrov2().unwrap();
    let mut scenario = base(20.0);
    scenario.start = Some([p[0], p[1] + 3.0, p[2]]);
    scenario.current.speed_mps = 0.9;
    let world = on_the_line(&scenario);
    let mut peak = std::collections::HashMap::new();
    for v in [Variant::CoMpc1, Variant::EoMpc1, Variant::EoMpc3] {
        let mut policy = Policy::Mpc(Box::new(controller(
            v,
            &["solver.hessian=\"gauss-newton\""],
        )));
        let out = run(&mut policy, &world, &params, &mut |_, _| {}).unwrap();
        let solved: Vec<&LogRow> = out
            .rows
            .iter()
            .filter(|r| r.status == Some(StepStatus::Solved))
            .collect();
        assert!(solved.len() > out.rows.len() / 2, "{v}: most steps solve");
        let p = solved
            .iter()
            .map(|r| r.planned_power_max_w)
            .fold(0.0, f64::max);
        if v != Variant::CoMpc1 {
            assert!(p <= 500.0 + 1e-6, "{v}: planned |p| = {p} W");
            assert!(
                Metrics::of(&out).power_constraint_active_fraction > 0.0,
                "{v}: the bound binds somewhere"
            );
        }
        peak.insert(v, p);
    }
    assert!(
        peak[&Variant::CoMpc1] > 500.0,
        "without the constraint the plan exceeds it: {peak:?}"
    );
}

fn row(t: f64, pos_err: f64, power: f64) -> LogRow {
    LogRow {
        t,
        state: [0.0; 12],
        reference: [0.0; 12],
        position_error_m: pos_err,
        orientation_error_deg: 2.0 * pos_err,
        linear_velocity_error_mps: 0.1,
        angular_velocity_error_radps: 0.0,
        command: [power / 10.0; 6],
        thrust: [0.0; 6],
        thruster_power_w: [power / 6.0; 6],
        total_power_w: power,
        system_power_w: 0.0,
        planned_power_max_w: if t > 0.3 { 499.5 } else { 100.0 },
        power_bound_reached: t > 0.3,
        energy_wh: 0.0,
        status: Some(StepStatus::Solved),
        solver_status: "solved".into(),
        iterations: (10.0 * t) as usize,
        solve_time_us: 100.0 * (1.0 + t),
        predicted_cost: 0.0,
        bounds_relaxed: false,
        source: None,
        max_iter: 100,
        deadline_missed: false,
        failure_action: None,
        measurement: Default::default(),
        current_estimate_mps: [0.1 * t, -0.2, f64::NAN],
    }
}

fn hand_made_log(rows: Vec<LogRow>) -> Log {
    let mut scenario = base(0.8);
    scenario.current.speed_mps = 0.5;
    let end_t = 0.2 * rows.len() as f64;
    Log {
        policy: "test".into(),
        interval_s: 0.2,
        power: uuv::power::PowerModel::from_params(&VehicleParams::rexrov2().unwrap()),
        scenario,
        rows,
        end: EndState {
            t: end_t,
            state: [1.0; 12],
            velocity_world: [0.0; 3],
            energy_wh: 12.5,
        },
    }
}

#[test]
fn metrics_on_a_hand_made_log() {
    // Errors 0, 1, 2, 3 → MAE 1.5; powers 10, 20, 30, 40 → peak 40, mean 25.
    let rows: Vec<LogRow> = (0..4)
        .map(|k| row(0.2 * k as f64, k as f64, 10.0 * (k + 1) as f64))
        .collect();
    let log = hand_made_log(rows);
    let m = Metrics::of(&log);
    assert_eq!(m.position_mae_m, 1.5);
    assert_eq!(m.orientation_mae_deg, 3.0);
    assert!((m.linear_velocity_mae_mps - 0.1).abs() < 1e-15);
    assert_eq!(m.peak_power_w, 40.0);
    assert_eq!(m.mean_power_w, 25.0);
    assert_eq!(m.energy_wh, 12.5);
    // Eq. 35 by hand: each command (power/10 N on all six) held over its 0.2 s.
    let power = uuv::power::PowerModel::from_params(&VehicleParams::rexrov2().unwrap());
    let by_hand: f64 = (1..=4)
        .map(|k| uuv::power::total_power(&power, &[k as f64; 6]) * 0.2)
        .sum::<f64>()
        / 3600.0;
    assert!((m.energy_command_wh - by_hand).abs() < 1e-15 * (1.0 + by_hand));
    assert_eq!(
        m.power_constraint_active_fraction, 0.5,
        "two of four plans reach 499 W or more"
    );
    assert!((m.duration_s - 0.8).abs() < 1e-12);
    assert!(
        (m.solve_time_median_us - 130.0).abs() < 1e-9,
        "{}",
        m.solve_time_median_us
    );
    assert_eq!(
        mean_absolute_error([-1.0, 1.0, -3.0].into_iter()),
        5.0 / 3.0
    );
    assert!(mean_absolute_error(std::iter::empty()).is_nan());
}

/// A run's log written as MCAP: every row's state, reference and command, and the
/// diagnostics of the control steps only, at the rows' times.
#[test]
fn a_log_written_as_mcap_reads_back() {
    use rosmsg::{DiagnosticArray, Float64MultiArray, Message, Odometry};
    let mut rows: Vec<LogRow> = (0..6).map(|k| row(0.2 * k as f64, 0.1, 50.0)).collect();
    for (k, r) in rows.iter_mut().enumerate() {
        r.state[0] = 30.0 + k as f64;
        r.reference[0] = 31.0 + k as f64;
        r.command = [10.0 * k as f64, -5.0, 0.0, 1.0, 2.0, 3.0];
    }
    rows[3].status = None; // a row between control steps
    rows[4].status = Some(StepStatus::Failed);
    let dir = std::env::temp_dir().join(format!("eompc-log-mcap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bag");
    let written = sim::record::write_log(
        &path,
        &hand_made_log(rows.clone()),
        sim::record::RecorderOptions::default(),
    )
    .unwrap();
    assert_eq!(written, path);
    let bytes = std::fs::read(path.join("bag_0.mcap")).unwrap();
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let k = (m.log_time as f64 * 1e-9 / 0.2).round() as usize;
        *counts.entry(m.channel.topic.clone()).or_default() += 1;
        match m.channel.topic.as_str() {
            "/rexrov2/pose_gt" => {
                let o = Odometry::from_cdr(&m.data).unwrap();
                let back = rosmsg::state_from_odometry(&o, Some(0.0), 1e-9)
                    .unwrap()
                    .state;
                // The rows' states, then the state at the end.
                let expected = rows.get(k).map_or(1.0, |r| r.state[0]);
                assert!((back[0] - expected).abs() < 1e-12, "pose {k}");
            }
            "/rexrov2/eompc/reference" => {
                let o = Odometry::from_cdr(&m.data).unwrap();
                let back = rosmsg::state_from_odometry(&o, Some(0.0), 1e-9)
                    .unwrap()
                    .state;
                assert!((back[0] - rows[k].reference[0]).abs() < 1e-12);
            }
            "/rexrov2/eompc/thrust" => {
                let a = Float64MultiArray::from_cdr(&m.data).unwrap();
                assert_eq!(a.data, rows[k].command.to_vec());
            }
            "/rexrov2/eompc/path" => {
                let p = rosmsg::Path::from_cdr(&m.data).unwrap();
                let x: Vec<f64> = p.poses.iter().map(|p| p.pose.position.x).collect();
                let expected: Vec<f64> = rows.iter().map(|r| r.reference[0]).collect();
                assert_eq!(x, expected, "one pose per row, the reference's");
            }
            "/rexrov2/eompc/tracking_error" => {
                let a = Float64MultiArray::from_cdr(&m.data).unwrap();
                assert_eq!(a.data[0], rows[k].position_error_m);
                assert_eq!(a.data[3], rows[k].angular_velocity_error_radps);
            }
            "/rexrov2/eompc/diagnostics" => {
                assert_ne!(k, 3, "no diagnostics between control steps");
                let d = DiagnosticArray::from_cdr(&m.data).unwrap();
                let s = &d.status[0];
                assert_eq!(
                    s.value("iterations"),
                    Some(rows[k].iterations.to_string().as_str())
                );
                // a failed step is a warning, a solved one OK
                assert_eq!(s.level == rosmsg::Level::Ok as u8, k != 4, "step {k}");
            }
            _ => {}
        }
    }
    assert_eq!(counts["/rexrov2/pose_gt"], 7, "six steps and the end");
    assert_eq!(counts["/rexrov2/eompc/thrust"], 6);
    assert_eq!(counts["/rexrov2/thrusters/id_0/input"], 6);
    assert_eq!(counts["/rexrov2/eompc/diagnostics"], 5);
    assert_eq!(counts["/rexrov2/eompc/cycle"], 5);
    assert_eq!(counts["/tf"], 7);
    assert_eq!(counts["/rexrov2/eompc/path"], 1);
    assert_eq!(counts["/rexrov2/eompc/thruster_power"], 6);
    assert_eq!(counts["/rexrov2/eompc/tracking_error"], 6);
    let _ = std::fs::remove_dir_all(&dir);
}
