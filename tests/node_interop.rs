//! `eompc node` against an independent DDS implementation: Eclipse Cyclone DDS (PyPI
//! `cyclonedds`) playing the vehicle on the ROS 2 wire names (tests/interop/peer.py).
//!
//! Checks the command rate, every command against `mpc::Controller::step` on the same states
//! and targets (the node runs EO-MPC1; the test replays the cycles' inputs in order through its
//! own controller, which must give the same thrusts), that bad state messages are refused (and
//! counted) and never steer, zero thrust
//! once the states stop, and zero thrust plus exit status 0 after SIGTERM. Prints the node's
//! jitter and latency and the wire latency the peer saw.
//!
//! Needs `scripts/setup-python.sh` (a venv in target/pyenv). Without it the test says
//! SKIPPED loudly and passes, unless `EOMPC_REQUIRE_INTEROP` is set (CI sets it): then it
//! fails.

use serde_json::Value;
use std::process::{Child, Command, Stdio};

#[path = "interop/python.rs"]
mod python;
use python::{python_with, root};
use std::time::{Duration, Instant};

const RATE_HZ: f64 = 10.0;
/// The node's controller: EO-MPC1 at the test's rate, Gauss–Newton so that even the cold first
/// solve fits in a period.
const CONTROLLER_OVERRIDE: &str = "solver.hessian=\"gauss-newton\"";

/// The same controller in-process.
fn controller() -> mpc::Controller {
    let text = mpc::PAPER_CONFIGS
        .iter()
        .find(|(v, _)| *v == mpc::Variant::EoMpc1)
        .expect("EO-MPC1")
        .1;
    let cfg = mpc::ControllerConfig::with_overrides(
        text,
        "test",
        &[
            CONTROLLER_OVERRIDE.to_string(),
            format!("rate_hz={RATE_HZ}"),
        ],
    )
    .expect("config");
    mpc::Controller::new(cfg, &uuv::VehicleParams::rexrov2().expect("RexROV 2"))
        .expect("controller")
}

fn wait_with_timeout(child: &mut Child, limit: Duration, what: &str) -> std::process::ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("try_wait") {
            return status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what} did not finish within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn ns_of_stamp(text: &str) -> Option<i64> {
    let (sec, nsec) = text.split_once('.')?;
    Some(sec.parse::<i64>().ok()? * 1_000_000_000 + nsec.parse::<i64>().ok()?)
}

fn percentiles(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(f64::total_cmp);
    let rank = |p: f64| v[((p * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1];
    (rank(0.5), rank(0.99), v[v.len() - 1])
}

fn as_f64(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn state_of(v: &Value) -> [f64; 12] {
    let a = v.as_array().expect("state array");
    core::array::from_fn(|i| as_f64(&a[i]))
}

#[test]
#[cfg_attr(
    not(feature = "interop"),
    ignore = "needs target/pyenv (scripts/setup-python.sh); scripts/test.sh runs it with --features interop"
)]
fn node_interoperates_with_cyclone_dds() {
    let Some(py) = python_with("node_interop", &["cyclonedds.domain"]) else {
        return;
    };
    let domain = 100 + (std::process::id() % 100) as u16;
    let dir = std::env::temp_dir().join(format!("eompc-interop-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let out = dir.join("peer.json");

    let mut node = Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args([
            "node",
            "--json",
            "--controller",
            "eo-mpc1",
            "--set",
            CONTROLLER_OVERRIDE,
            "--rate",
            &RATE_HZ.to_string(),
            "--duration",
            "60",
        ])
        .args(["--domain-id", &domain.to_string(), "--state-timeout", "0.5"])
        .env_remove("ROS_DOMAIN_ID")
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("start eompc node");
    let mut peer = Command::new(&py)
        .arg(root().join("tests/interop/peer.py"))
        .args([
            "--domain",
            &domain.to_string(),
            "--node-pid",
            &node.id().to_string(),
        ])
        .arg("--out")
        .arg(&out)
        .stderr(Stdio::inherit())
        .spawn()
        .expect("start the Cyclone DDS peer");
    let peer_status = wait_with_timeout(&mut peer, Duration::from_secs(90), "the peer");
    if !peer_status.success() {
        let _ = node.kill();
        panic!("the peer failed: {peer_status}");
    }
    let node_status = wait_with_timeout(&mut node, Duration::from_secs(10), "eompc node");
    let mut stdout = String::new();
    if let Some(mut s) = node.stdout.take() {
        use std::io::Read;
        let _ = s.read_to_string(&mut stdout);
    }
    assert!(
        node_status.success(),
        "eompc node exited with {node_status} after SIGTERM"
    );
    let summary: Value = serde_json::from_str(stdout.trim()).expect("node summary JSON");
    let result: Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("peer output")).expect("JSON");
    let _ = std::fs::remove_dir_all(&dir);
    check(&result, &summary);
}

struct Cycle<'a> {
    stamp: i64,
    values: &'a serde_json::Map<String, Value>,
    level: u64,
    message: &'a str,
}

fn check(r: &Value, summary: &Value) {
    let params = uuv::VehicleParams::rexrov2().expect("RexROV 2");
    let c_t = params.thrusters.rotor_coefficient;
    let mut law = controller();
    let publish_start = r["publish_start_ns"].as_i64().expect("start");
    let publish_end = r["publish_end_ns"].as_i64().expect("end");
    let sigterm = r["sigterm_ns"].as_i64().expect("sigterm");
    let target = state_of(&r["target"]);

    let cycles: Vec<Cycle> = r["diagnostics"]
        .as_array()
        .expect("diagnostics")
        .iter()
        .map(|d| Cycle {
            stamp: d["stamp_ns"].as_i64().expect("stamp"),
            values: d["values"].as_object().expect("values"),
            level: d["level"].as_u64().expect("level"),
            message: d["message"].as_str().unwrap_or(""),
        })
        .collect();
    assert!(!cycles.is_empty(), "no diagnostics received");
    let thrusters: Vec<Vec<(i64, i64, f64)>> = r["thrusters"]
        .as_array()
        .expect("thrusters")
        .iter()
        .map(|msgs| {
            msgs.as_array()
                .expect("messages")
                .iter()
                .map(|m| {
                    (
                        m["t_ns"].as_i64().unwrap(),
                        m["stamp_ns"].as_i64().unwrap(),
                        as_f64(&m["data"]),
                    )
                })
                .collect()
        })
        .collect();
    assert_eq!(thrusters.len(), 6);
    let omega_at = |i: usize, stamp: i64| thrusters[i].iter().find(|m| m.1 == stamp).copied();
    let sent: std::collections::HashMap<i64, [f64; 12]> = r["sent"]
        .as_array()
        .expect("sent")
        .iter()
        .map(|s| (s["stamp_ns"].as_i64().unwrap(), state_of(&s["state"])))
        .collect();
    let bad: Vec<(i64, String)> = r["bad"]
        .as_array()
        .expect("bad")
        .iter()
        .map(|b| {
            (
                b["stamp_ns"].as_i64().unwrap(),
                b["kind"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let value = |c: &Cycle, key: &str| {
        c.values
            .get(key)
            .and_then(|v| v.as_str())
            .unwrap_or("")
            .to_string()
    };

    // 1. Rate: thruster 0's commands while the peer published.
    let arrivals: Vec<i64> = thrusters[0]
        .iter()
        .filter(|m| m.1 > publish_start && m.1 < publish_end)
        .map(|m| m.0)
        .collect();
    let window_s = (publish_end - publish_start) as f64 * 1e-9;
    let expected = window_s * RATE_HZ;
    assert!(
        (arrivals.len() as f64 - expected).abs() <= 3.0,
        "{} commands in {window_s:.2} s at {RATE_HZ} Hz (expected about {expected:.0})",
        arrivals.len()
    );
    let gaps: Vec<f64> = arrivals
        .windows(2)
        .map(|w| (w[1] - w[0]) as f64 * 1e-9)
        .collect();
    let (gap_p50, _, gap_max) = percentiles(gaps);
    assert!(
        (gap_p50 * RATE_HZ - 1.0).abs() < 0.1,
        "median command interval {gap_p50} s"
    );
    assert!(gap_max < 2.5 / RATE_HZ, "a command interval of {gap_max} s");

    // 2. Values: each tracking command equals Controller::step on the state and target it used,
    //    the cycles replayed in order (the MPC's warm start makes it depend on its history).
    let mut checked = 0;
    let mut wire_latency_us = Vec::new();
    for c in cycles.iter().filter(|c| value(c, "zero_thrust") == "false") {
        // A solve the node stopped at its deadline (wall time: a loaded machine) sent its best
        // iterate; the replay has no deadline, so from there on the warm starts differ.
        if value(c, "solver_deadlines_missed") != "0" {
            break;
        }
        assert_eq!(
            value(c, "target_source"),
            "topic",
            "the target topic was not used"
        );
        let state_stamp =
            ns_of_stamp(&value(c, "state_stamp")).expect("a tracking cycle has a state");
        assert!(
            !bad.iter().any(|(s, _)| *s == state_stamp),
            "a refused message steered cycle {}",
            value(c, "cycle")
        );
        let state = sent
            .get(&state_stamp)
            .expect("the state used was one we sent");
        // The controller samples its reference itself (a held target here, its yaw moved into
        // the state's branch), exactly as in the node.
        let f = law.step(state, 0.0, &mpc::Hold(target)).thrust;
        for (i, fi) in f.iter().enumerate() {
            let Some((received, _, omega)) = omega_at(i, c.stamp) else {
                continue;
            };
            let expected_omega = (fi.abs() / c_t).sqrt().copysign(*fi);
            assert!(
                (omega - expected_omega).abs() <= 1e-6 * (1.0 + expected_omega.abs()),
                "cycle {} thruster {i}: omega {omega} vs the law's {expected_omega} (f = {fi}; \
                 the node's solve took {} µs, {} iterations)",
                value(c, "cycle"),
                value(c, "solve_time_us"),
                value(c, "iterations"),
            );
            if i == 0 && value(c, "state_is_new") == "true" {
                wire_latency_us.push((received - state_stamp) as f64 * 1e-3);
            }
            checked += 1;
        }
    }
    assert!(
        checked >= 6 * 30,
        "only {checked} thruster commands were checked against the law"
    );
    // The thrust topic carries the same f_T (C_T ω|ω|), finite and within ±800 N.
    for m in r["thrust"].as_array().expect("thrust") {
        let f: Vec<f64> = m["data"].as_array().unwrap().iter().map(as_f64).collect();
        assert_eq!(f.len(), 6);
        assert!(
            f.iter().all(|x| x.is_finite() && x.abs() <= 800.0 + 1e-9),
            "bad thrust {f:?}"
        );
    }

    // 3. Every bad message was refused and counted, by reason.
    let last = cycles.iter().max_by_key(|c| c.stamp).expect("cycles");
    for (key, kind) in [
        ("rejected_non_finite", "nan"),
        ("rejected_quaternion", "quaternion"),
        ("rejected_stale", "stale"),
        ("rejected_future", "future"),
        ("rejected_out_of_order", "out_of_order"),
    ] {
        let sent_bad = bad.iter().filter(|(_, k)| k == kind).count();
        assert_eq!(value(last, key), sent_bad.to_string(), "{key}");
    }
    let superseded: u64 = value(last, "states_superseded")
        .parse()
        .expect("superseded");
    assert!(
        superseded >= 39,
        "a burst of 40 should supersede 39 states, counted {superseded}"
    );

    // 4. No fresh state: zero thrust, said so, from timeout + one period after the last state.
    let quiet: Vec<&Cycle> = cycles
        .iter()
        .filter(|c| c.stamp > publish_end + 600_000_000 && c.stamp < sigterm)
        .collect();
    assert!(
        quiet.len() >= 5,
        "only {} cycles after the states stopped",
        quiet.len()
    );
    for c in &quiet {
        assert_eq!(c.level, 3, "stale cycle level");
        assert!(
            c.message.contains("no fresh state"),
            "message `{}`",
            c.message
        );
        for i in 0..6 {
            if let Some((_, _, omega)) = omega_at(i, c.stamp) {
                assert_eq!(omega, 0.0, "thruster {i} not zero while stale");
            }
        }
    }

    // 5. SIGTERM: the last command on every thruster is zero, sent after the signal.
    for (i, msgs) in thrusters.iter().enumerate() {
        let (_, stamp, omega) = *msgs.last().expect("messages");
        assert_eq!(omega, 0.0, "thruster {i} last command");
        assert!(stamp >= sigterm, "thruster {i}: no command after SIGTERM");
    }
    assert!(
        cycles
            .iter()
            .any(|c| c.message.contains("shut down: zero thrust")),
        "no shutdown diagnostics"
    );

    let (p50, p99, max) = percentiles(wire_latency_us);
    eprintln!(
        "node_interop: {checked} commands checked; wire latency (Cyclone publish -> Cyclone \
         receive of the command from that state) p50 {p50:.0} us, p99 {p99:.0} us, max {max:.0} us"
    );
    eprintln!(
        "node_interop: node at {RATE_HZ} Hz: jitter {}, latency {}",
        summary["jitter"], summary["latency"]
    );
}
