//! `eompc trajectory` end to end: the summary, `--json`, `--out` files and the errors.

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

fn eompc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eompc"))
        .arg("trajectory")
        .args(args)
        .output()
        .expect("eompc runs")
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eompc-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).unwrap()
}

/// The one JSON value on stdout (fails on zero, several, or trailing text).
fn only_json(out: &Output) -> Value {
    let text = stdout(out);
    let values: Vec<Value> = serde_json::Deserializer::from_str(&text)
        .into_iter::<Value>()
        .collect::<Result<_, _>>()
        .unwrap_or_else(|e| panic!("stdout is not JSON ({e}): {text}"));
    assert_eq!(values.len(), 1, "expected exactly one JSON value: {text}");
    values.into_iter().next().unwrap()
}

#[test]
fn json_gives_exactly_one_object_with_the_summary_keys() {
    let out = eompc(&["--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v = only_json(&out);
    let object = v.as_object().expect("a JSON object");
    for key in [
        "waypoints",
        "length_m",
        "duration_s",
        "max_speed_mps",
        "start",
        "end",
    ] {
        assert!(object.contains_key(key), "missing {key}: {v}");
    }
    assert_eq!(v["waypoints"], 88);
    assert_eq!(v["start"], serde_json::json!([33.75, 0.0, -1.0]));
    assert_eq!(v["end"], serde_json::json!([33.75, 0.0, -5.0]));
    assert_eq!(v["reconstruction"], true);
    let duration = v["duration_s"].as_f64().unwrap();
    assert!((duration - 420.0).abs() <= 30.0, "{duration}");
    assert!(v["max_speed_mps"].as_f64().unwrap() <= 0.28 + 1e-10);
}

#[test]
fn the_text_summary_names_the_reconstruction_and_every_number() {
    let out = eompc(&[]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    for needle in [
        "reconstruction",
        "waypoints      88",
        "length_m",
        "duration_s",
        "max_speed_mps",
        "start          [33.75, 0.0, -1.0]",
        "end            [33.75, 0.0, -5.0]",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn an_unknown_preset_is_one_line_and_exit_status_2() {
    let out = eompc(&["--preset", "atlantis"]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("unknown preset `atlantis`") && err.contains("blue-endeavour"),
        "{err}"
    );
    assert!(stdout(&out).is_empty());
}

#[test]
fn missing_and_malformed_files_are_one_line_naming_the_problem() {
    let dir = temp_dir("bad");
    let missing = dir.join("missing.yaml");
    let out = eompc(&["--waypoints", missing.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("missing.yaml") && err.contains("cannot read"),
        "{err}"
    );

    let bad = dir.join("bad.yaml");
    std::fs::write(&bad, "- point: [0, 0, -1]\n  max_forward_speed: 0.2\n- point: [3, 0]\n  max_forward_speed: 0.2\n").unwrap();
    let out = eompc(&["--waypoints", bad.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("bad.yaml: waypoints[1].point"), "{err}");
    assert!(stdout(&out).is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_toml_waypoint_file_with_options_is_timed_as_asked() {
    let dir = temp_dir("toml");
    let file = dir.join("line.toml");
    std::fs::write(&file, "[[waypoints]]\npoint = [0, 0, -2]\nmax_forward_speed = 0.5\n[[waypoints]]\npoint = [10, 0, -2]\nmax_forward_speed = 0.5\n").unwrap();
    let out = eompc(&[
        "--waypoints",
        file.to_str().unwrap(),
        "--time-law",
        "lipb",
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v = only_json(&out);
    // 10 m at 0.5 m/s under LIPB
    assert_eq!(v["duration_s"], 20.0);
    assert_eq!(v["reconstruction"], false);
    let out = eompc(&["--waypoints", file.to_str().unwrap(), "--radius", "-1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("radius"), "{}", stderr(&out));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn out_writes_the_csv_and_both_figures_in_png_and_svg() {
    let dir = temp_dir("out");
    let out = eompc(&["--out", dir.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v = only_json(&out);
    let files: Vec<&str> = v["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert_eq!(files.len(), 5);
    let csv = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,vx,vy,vz"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let duration = v["duration_s"].as_f64().unwrap();
    // 10 Hz from 0 to the end, the end included
    assert_eq!(rows.len(), (duration * 10.0).floor() as usize + 2);
    assert!(rows.iter().all(|r| r.len() == 16));
    assert_eq!(&rows[0][1..4], &[33.75, 0.0, -1.0]);
    assert_eq!(&rows[rows.len() - 1][1..4], &[33.75, 0.0, -5.0]);
    for name in ["top_view.png", "top_view.svg", "view_3d.png", "view_3d.svg"] {
        let path = dir.join(name);
        assert!(files.contains(&path.to_str().unwrap()), "{name} not listed");
        let bytes = std::fs::read(&path).unwrap();
        assert!(bytes.len() > 10_000, "{name} is too small");
    }
    let svg = std::fs::read_to_string(dir.join("top_view.svg")).unwrap();
    assert!(svg.contains("reconstructed trajectory"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The CSV's row rate is bounded as a controller's (0.1–1000 Hz): `--rate 1e300 --out`
/// panicked with a capacity overflow (exit 101), found by `tests/fuzz_cli.rs`.
#[test]
fn an_absurd_csv_rate_exits_2() {
    let dir = temp_dir("traj-rate");
    for rate in ["1e300", "1001", "0.01", "-1"] {
        let out = eompc(&["--rate", rate, "--out", dir.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{rate}: {}", stderr(&out));
        assert!(stderr(&out).contains("[0.1, 1000] Hz"), "{}", stderr(&out));
    }
    std::fs::remove_dir_all(&dir).ok();
}
