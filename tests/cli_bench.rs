//! `eompc bench solver`: one JSON object per variant asked for, EO-PF among them.

use std::process::Command;

#[test]
fn bench_solver_reports_eo_pf_beside_a_study_variant() {
    let out = Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args([
            "bench",
            "solver",
            "--variant",
            "eo-pf",
            "--variant",
            "EO-MPC1",
            "--steps",
            "5",
            "--json",
        ])
        .output()
        .expect("run eompc");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let reports: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let reports = reports.as_array().expect("an array");
    let names: Vec<&str> = reports
        .iter()
        .map(|r| r["variant"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["EO-PF", "EO-MPC1"]);
    for r in reports {
        assert_eq!(r["steps"], 5);
        assert!(r["median_us"].as_f64().is_some_and(|t| t > 0.0), "{r}");
        assert!(r["iterations_max"].as_u64().is_some_and(|i| i >= 1), "{r}");
    }
}
