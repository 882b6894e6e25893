//! Scenario, scenario-set and campaign files that do not parse, whose values have the wrong
//! type, or that cannot be run are refused with the line or the field path (found by
//! `crates/fuzzing`: these errors once said only "duplicate key" or "wanted string or
//! table", and a NaN or negative noise σ was accepted).

use sim::experiment::campaign::CampaignSpec;
use sim::experiment::ScenarioSet;
use sim::scenario::Scenario;

const CAMPAIGN: &str = include_str!("../../../configs/campaigns/default.toml");
const STUDY: &str = include_str!("../../../configs/scenarios/study.toml");

#[test]
fn a_syntax_error_gives_its_line() {
    let text = CAMPAIGN.replacen("seed = 11", "seed = 11\nseed = 12", 1);
    let line = text.lines().position(|l| l == "seed = 12").unwrap() + 1;
    let e = CampaignSpec::from_toml_str(&text, "spec.toml").unwrap_err();
    assert!(
        e.to_string()
            .contains(&format!("line {line}: duplicate key")),
        "{e}"
    );
}

#[test]
fn a_wrong_type_gives_the_field_path() {
    let text = STUDY.replacen(
        "reference = { preset = \"blue-endeavour\" }",
        "reference = 5",
        1,
    );
    let e = ScenarioSet::from_toml_str(&text, "set.toml").unwrap_err();
    assert_eq!(e.field.as_deref(), Some("scenario.reference"), "{e}");
    let text = CAMPAIGN.replacen("probability = 0.5\nmass", "probability = \"half\"\nmass", 1);
    let e = CampaignSpec::from_toml_str(&text, "spec.toml").unwrap_err();
    assert_eq!(e.field.as_deref(), Some("faults.mismatch"), "{e}");
    assert!(e.to_string().contains("line 68: `probability`"), "{e}");
    let e = Scenario::from_toml_str(
        "reference = { preset = \"blue-endeavour\" }\n[plant]\nstep_s = \"fast\"\n",
        "s.toml",
    )
    .unwrap_err();
    assert_eq!(e.field, "plant.step_s", "{e}");
    assert!(e.to_string().contains("s.toml: line 3"), "{e}");
}

#[test]
fn a_noise_sigma_must_be_finite_and_not_negative() {
    let scenario = |sigma: &str| {
        Scenario::from_toml_str(
            &format!(
                "reference = {{ preset = \"blue-endeavour\" }}\n[plant.noise]\nseed = 1\n\
                 position = 0.01\nangle = {sigma}\nlinear_velocity = 0.0\nangular_velocity = 0.0\n"
            ),
            "s.toml",
        )
    };
    assert!(scenario("0.001").is_ok());
    for sigma in ["nan", "-0.01", "inf", "1e300"] {
        let e = scenario(sigma).unwrap_err();
        assert_eq!(e.field, "plant.noise.angle", "{sigma}: {e}");
    }
}
