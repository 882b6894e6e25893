//! `eompc plan`: a short L-shaped path planned end to end (JSON keys, the folder's files and
//! plan.csv's columns), and bad input named with exit status 2.

use serde_json::Value;
use std::process::{Command, Output};

fn eompc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eompc"))
        .arg("plan")
        .args(args)
        .output()
        .expect("eompc runs")
}

const PATH: &str = "inertial_frame_id: world
waypoints:
- point: [0.0, 0.0, -5.0]
  max_forward_speed: 0.28
- point: [6.0, 0.0, -5.0]
  max_forward_speed: 0.28
- point: [6.0, 4.0, -5.0]
  max_forward_speed: 0.28
";

#[test]
fn a_short_path_is_planned_and_written() {
    let dir = std::env::temp_dir().join(format!("eompc-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("l.yaml");
    std::fs::write(&path, PATH).unwrap();
    let out_dir = dir.join("out");
    let out = eompc(&[
        "--waypoints",
        path.to_str().unwrap(),
        "--set",
        "grid.stage_s=0.5",
        "--json",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{out:?}");
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "energy_wh",
        "duration_s",
        "stages",
        "solve_time_s",
        "max_cross_track_m",
        "max_ground_speed_mps",
        "kkt_residual",
    ] {
        assert!(v[key].is_number(), "{key}: {v}");
    }
    assert!(v["kkt_residual"].as_f64().unwrap() < 1e-6, "{v}");
    assert!(
        v["max_ground_speed_mps"].as_f64().unwrap() <= 0.28 * (1.0 + 1e-6),
        "{v}"
    );
    assert_eq!(v["violations"], Value::Array(vec![]), "{v}");
    let csv = std::fs::read_to_string(out_dir.join("plan.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("t,s,x,y,z,roll,pitch,yaw,u,v,w,p,q,r,thrust_1_n"),
        "{header}"
    );
    assert!(header.ends_with("thrust_6_n,power_w"), "{header}");
    assert_eq!(
        csv.lines().count(),
        v["stages"].as_u64().unwrap() as usize + 2
    );
    for f in [
        "plan.json",
        "plan.toml",
        "figures/power.svg",
        "figures/speed_along_path.png",
        "figures/top_view.svg",
    ] {
        assert!(out_dir.join(f).is_file(), "{f}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_limits_exit_2_naming_the_field() {
    for (set, field) in [
        ("inspection.cross_track_m=-0.5", "inspection.cross_track_m"),
        (
            "inspection.heading_band_deg=200",
            "inspection.heading_band_deg",
        ),
        ("grid.substeps=0", "grid.substeps"),
        ("inspection.nonsense=1", "nonsense"),
    ] {
        let out = eompc(&["--set", set]);
        assert_eq!(out.status.code(), Some(2), "{set}: {out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(field), "{set}: {err}");
    }
    let out = eompc(&["--current", "nan"]);
    assert_eq!(out.status.code(), Some(2), "{out:?}");
}

#[test]
fn eo_pf_bad_input_exits_2_naming_it() {
    let sim = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_eompc"))
            .arg("simulate")
            .args(args)
            .output()
            .expect("eompc runs")
    };
    for (args, named) in [
        (
            &["--controller", "co-mpc1", "--plan", "plan.csv"][..],
            "--plan",
        ),
        (
            &["--controller", "eo-pf", "--plan", "/nonexistent/plan.csv"][..],
            "plan.csv",
        ),
        (
            &["--controller", "eo-pf", "--set", "horizon.stages=0"][..],
            "horizon.stages",
        ),
        (
            &[
                "--controller",
                "eo-pf",
                "--set",
                "guidance.weight_w_per_m2=-1",
            ][..],
            "guidance.weight_w_per_m2",
        ),
    ] {
        let out = sim(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(named), "{args:?}: {err}");
    }
}
