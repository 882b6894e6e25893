//! `eompc analyze convexity`: the §4.1 test on the RexROV 2 B_T, as text and as one JSON object;
//! `eompc analyze levers` refuses a bad step before planning.

use serde_json::Value;
use std::process::{Command, Output};

fn eompc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args(["analyze", "convexity"])
        .args(args)
        .output()
        .expect("eompc runs")
}

#[test]
fn json_is_one_object_with_paired_eigenvalues_and_the_verdict() {
    let out = eompc(&["--json"]);
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8(out.stdout).unwrap();
    let values: Vec<Value> = serde_json::Deserializer::from_str(&text)
        .into_iter::<Value>()
        .collect::<Result<_, _>>()
        .unwrap();
    assert_eq!(values.len(), 1, "{text}");
    let v = &values[0];
    assert_eq!(v["curvature"], "non_convex");
    let eig: Vec<f64> = v["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let sigma: Vec<f64> = v["singular_values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!((eig.len(), sigma.len()), (12, 6));
    for (i, s) in sigma.iter().enumerate() {
        assert!((eig[11 - i] - s).abs() < 1e-9 && (eig[i] + s).abs() < 1e-9);
    }
    assert!(v["min_eigenvalue"].as_f64().unwrap() < 0.0);
    // the embedded RexROV 2 B_T, first row
    assert_eq!(v["allocation"][0][5], 0.9063);
}

#[test]
fn text_says_the_power_is_non_convex_and_a_bad_vehicle_file_is_named() {
    let out = eompc(&[]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("non-convex") && text.contains("[[0, B_Tᵀ], [B_T, 0]]"));
    let out = eompc(&["--vehicle", "/nonexistent/vehicle.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("/nonexistent/vehicle.toml"));
}

/// `eompc analyze levers` checks every step's limits before its first plan (each takes
/// 15–60 s): a bad one exits 2, naming the field.
#[test]
fn a_bad_lever_step_exits_2_naming_the_field_before_planning() {
    for (args, field) in [
        (&["--speed-cap", "-1"][..], "max_ground_speed_mps"),
        (&["--band", "200"][..], "heading_band_deg"),
        (&["--current", "-1"][..], "--current"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_eompc"))
            .args(["analyze", "levers"])
            .args(args)
            .output()
            .expect("eompc runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(field), "{args:?}: {err}");
    }
}
