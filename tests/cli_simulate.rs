//! `eompc simulate`: the JSON it prints, the files it writes, and its errors (exit status 2).

use std::path::PathBuf;
use std::process::{Command, Output};

fn eompc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args(args)
        .output()
        .expect("run eompc")
}

fn numbers(v: &serde_json::Value, key: &str, n: usize) -> Vec<f64> {
    let a = v[key]
        .as_array()
        .unwrap_or_else(|| panic!("{key} is an array"));
    assert_eq!(a.len(), n, "{key} has {n} numbers");
    a.iter().map(|x| x.as_f64().expect("number")).collect()
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eompc-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn idle_run_prints_one_json_object_with_the_required_keys() {
    let out = eompc(&[
        "simulate",
        "--controller",
        "idle",
        "--current",
        "0.5",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&text).expect("stdout is exactly one JSON value");
    assert!(json.is_object());
    let state = numbers(&json, "final_state", 12);
    let velocity = numbers(&json, "final_velocity_world", 3);
    assert_eq!(json["duration_s"].as_f64(), Some(60.0));
    assert_eq!(json["energy_wh"].as_f64(), Some(0.0), "idle uses no energy");
    // 60 s from z = -5: floats up to the surface and drifts with the +y current
    assert!(state[2] > -1.0 && state[2] < 0.0, "z = {}", state[2]);
    assert!(state[1] > 10.0, "drifted along +y: y = {}", state[1]);
    assert!(velocity[1] > 0.4, "world vy = {}", velocity[1]);
}

#[test]
fn out_dir_gets_log_and_metrics() {
    let dir = temp_dir("out");
    let nested = dir.join("a/b");
    let out = eompc(&[
        "simulate",
        "--controller",
        "idle",
        "--current",
        "0.9",
        "--current-direction",
        "0",
        "--duration",
        "5",
        "--start",
        "0,0,-20",
        "--out",
        nested.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The one log of every policy: a row per control step, then the end.
    let log = std::fs::read_to_string(nested.join("log.csv")).unwrap();
    let mut lines = log.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "t");
    for column in [
        "x",
        "ref_x",
        "command_6_n",
        "thrust_6_n",
        "energy_wh",
        "status",
    ] {
        assert!(header.contains(&column), "column {column} in {header:?}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 51, "10 Hz for 5 s, then the end");
    assert!(rows.iter().all(|r| r.len() == header.len()));
    let status = header.iter().position(|c| *c == "status").unwrap();
    assert!(rows[..50].iter().all(|r| r[status] == "idle"));
    let end = rows.last().unwrap();
    assert_eq!((end[0], end[status]), ("5", "end"));
    let x = |r: &Vec<&str>| r[1].parse::<f64>().unwrap();
    // A 0.9 m/s current toward +x carries the vehicle along +x.
    assert!(
        x(end) - x(&rows[0]) > 1.0,
        "drifted {} m",
        x(end) - x(&rows[0])
    );
    let run = std::fs::read_to_string(nested.join("run.toml")).unwrap();
    assert!(
        run.contains("speed_mps = 0.9") && run.contains("direction_deg = 0.0"),
        "{run}"
    );
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(nested.join("metrics.json")).unwrap())
            .unwrap();
    assert_eq!(metrics["controller"], "idle");
    assert_eq!(metrics["steps"], 50);
    assert!(!nested.join("log.csv.tmp").exists());
    // The metrics come back from the log alone.
    let again = eompc(&["metrics", nested.to_str().unwrap(), "--json"]);
    assert!(again.status.success());
    let again: serde_json::Value = serde_json::from_slice(&again.stdout).unwrap();
    assert_eq!(again, metrics);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_arguments_exit_2_naming_the_problem() {
    let cases: &[(&[&str], &str)] = &[
        (&["--start", "1,2"], "--start"),
        (&["--start", "1,x,3"], "--start"),
        (&["--duration", "-3"], "--duration"),
        (&["--current", "nan"], "--current"),
        (&["--current", "inf"], "--current"),
        (&["--current", "-0.5"], "--current"),
        (&["--current-direction", "inf"], "--current-direction"),
        (&["--log-rate", "0"], "--log-rate"),
        (&["--controller-typo"], "--controller-typo"),
    ];
    for (extra, name) in cases {
        let mut args = vec!["simulate", "--controller", "idle"];
        args.extend_from_slice(extra);
        let out = eompc(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(name),
            "{args:?}: stderr {err:?} should name {name}"
        );
        assert!(out.stdout.is_empty());
    }
    let out = eompc(&["simulate", "--controller", "co-mpc9"]);
    assert_eq!(out.status.code(), Some(2));
}

/// A duration beyond what a run keeps in memory is refused before anything is allocated
/// (it once overflowed the log's capacity and panicked, exit 101).
#[test]
fn an_absurd_duration_exits_2_naming_the_field() {
    let dir = temp_dir("duration");
    for args in [
        vec!["simulate", "--controller", "idle", "--duration", "1e300"],
        vec!["simulate", "--controller", "eo-mpc1", "--duration", "1e300"],
        vec![
            "reproduce",
            "--duration",
            "1e300",
            "--out",
            dir.to_str().unwrap(),
        ],
    ] {
        let out = eompc(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("duration_s") && err.contains("1e300"),
            "{args:?}: {err}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// An idle run's row rate is bounded as a controller's (0.1–1000 Hz): `--log-rate 1e300`
/// once asked for more rows than a Vec can hold and panicked (exit 101).
#[test]
fn an_absurd_log_rate_exits_2_naming_the_field() {
    for rate in ["1e300", "1001", "0.01"] {
        let args = ["simulate", "--controller", "idle", "--log-rate", rate];
        let out = eompc(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{rate}: {err}");
        assert!(
            err.contains("idle_rate_hz") && err.contains("[0.1, 1000]"),
            "{rate}: {err}"
        );
    }
    // Within both bounds, but 10⁹ rows: refused before anything is allocated (it aborted,
    // exit 134, when the whole log was reserved up front).
    let args = [
        "simulate",
        "--controller",
        "idle",
        "--log-rate",
        "1000",
        "--duration",
        "1e6",
    ];
    let out = eompc(&args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("duration_s") && err.contains("control steps"),
        "{err}"
    );
}

/// The plant's integration step is bounded (10 µs to 0.1 s): `--step 1e-300` made a run of
/// 10^299 plant steps and hung.
#[test]
fn an_absurd_plant_step_exits_2_naming_the_field() {
    for step in ["1e-300", "1e-6", "0.5"] {
        let args = [
            "simulate",
            "--controller",
            "idle",
            "--duration",
            "0.4",
            "--step",
            step,
        ];
        let out = eompc(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{step}: {err}");
        assert!(
            err.contains("plant.step_s") && err.contains("[1e-5, 0.1]"),
            "{err}"
        );
    }
}

#[test]
fn bad_vehicle_file_exit_2_naming_file_and_field() {
    let dir = temp_dir("vehicle");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.toml");
    let text = uuv::REXROV2_TOML.replace("mass = 1862.87", "mass = -5.0");
    std::fs::write(&file, text).unwrap();
    let out = eompc(&[
        "simulate",
        "--controller",
        "idle",
        "--vehicle",
        file.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.toml") && err.contains("rigid_body.mass"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err:?}");
    let missing = eompc(&[
        "simulate",
        "--controller",
        "idle",
        "--vehicle",
        "/nonexistent/v.toml",
    ]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("/nonexistent/v.toml"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sensor_noise_from_the_command_line_reaches_the_run_and_bad_values_exit_2() {
    let dir = temp_dir("sensor-noise");
    let d = dir.to_str().unwrap();
    let out = eompc(&[
        "simulate",
        "--controller",
        "idle",
        "--duration",
        "1",
        "--sensor-noise",
        "0.1,0.01,0.02,0.003",
        "--out",
        d,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run: toml::Table = std::fs::read_to_string(dir.join("run.toml"))
        .unwrap()
        .parse()
        .unwrap();
    let noise = &run["scenario"]["plant"]["noise"];
    assert_eq!(noise["position"].as_float(), Some(0.1));
    assert_eq!(noise["angular_velocity"].as_float(), Some(0.003));
    let _ = std::fs::remove_dir_all(&dir);
    for bad in ["1,2", "1,2,-3,4", "loud"] {
        let out = eompc(&["simulate", "--controller", "idle", "--sensor-noise", bad]);
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("--sensor-noise"),
            "{bad}"
        );
    }
}
