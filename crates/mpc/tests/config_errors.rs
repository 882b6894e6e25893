//! A controller configuration that cannot be used is refused with an error that names the
//! field as the user wrote it (each found by `crates/fuzzing`).

use mpc::ControllerConfig;

const EO_MPC1: &str = mpc::PAPER_CONFIGS[1].1;

fn error_of(overrides: &[&str]) -> String {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    ControllerConfig::with_overrides(EO_MPC1, "eo-mpc1.toml", &overrides)
        .expect_err("refused")
        .to_string()
}

#[test]
fn a_wrong_type_names_the_field_path() {
    let text = EO_MPC1.replace("prediction = 15", "prediction = {}");
    assert_ne!(text, EO_MPC1);
    let e = ControllerConfig::from_toml_str(&text, "c.toml").unwrap_err();
    assert_eq!(e.field.as_deref(), Some("horizon.prediction"), "{e}");
    assert!(e.to_string().contains("expected usize"), "{e}");
    let e = error_of(&["weights.q=[1, 2]"]);
    assert!(e.contains("`weights.q`"), "{e}");
    let e = error_of(&["solver.tol=\"small\""]);
    assert!(e.contains("`solver.tol`"), "{e}");
}
