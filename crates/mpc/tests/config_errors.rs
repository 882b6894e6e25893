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

#[test]
fn an_override_error_names_the_key_typed() {
    // It named the internal `formulation.control_horizon`.
    let e = error_of(&["horizon.control=99"]);
    assert!(
        e.contains("`horizon.control`") && e.contains("(set by `horizon.control=99`)"),
        "{e}"
    );
    assert!(!e.contains("formulation"), "{e}");
    for (o, key) in [
        ("horizon.prediction=0", "`horizon.prediction`"),
        ("horizon.substeps=0", "`horizon.substeps`"),
        ("weights.gamma1=-1", "`weights.gamma1`"),
        ("constraints.power_min=600", "`constraints.power_max`"),
        (
            "constraints.position_bound=0",
            "`constraints.position_bound`",
        ),
    ] {
        let e = error_of(&[o]);
        assert!(e.contains(key), "{o}: {e}");
    }
}

#[test]
fn the_control_rate_is_bounded() {
    for rate in ["1e-9", "0.09", "1000.5", "1e300", "inf", "nan"] {
        let e = error_of(&[&format!("rate_hz={rate}")]);
        assert!(
            e.contains("`rate_hz`") && e.contains("[0.1, 1000]"),
            "{rate}: {e}"
        );
    }
    for rate in ["0.1", "1000"] {
        let overrides = vec![format!("rate_hz={rate}")];
        assert!(ControllerConfig::with_overrides(EO_MPC1, "c", &overrides).is_ok());
    }
}

#[test]
fn the_horizons_are_capped() {
    let e = error_of(&["horizon.prediction=1001", "horizon.control=5"]);
    assert!(
        e.contains("`horizon.prediction`") && e.contains("1..=1000"),
        "{e}"
    );
    let e = error_of(&["horizon.substeps=100000"]);
    assert!(
        e.contains("`horizon.substeps`") && e.contains("1..=1000"),
        "{e}"
    );
    let ok = vec!["horizon.prediction=1000".to_string()];
    assert!(ControllerConfig::with_overrides(EO_MPC1, "c", &ok).is_ok());
}
