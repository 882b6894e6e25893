//! Mutated vehicle, controller, scenario, site, campaign and scenario-set TOMLs and waypoint
//! files (lines dropped, repeated, swapped; values replaced by wrong types, non-finite and
//! absurd numbers; random characters; cuts): each loader returns Ok or an error that says
//! where — a line or the field — and never panics. What loads is usable: a loaded
//! scenario's numbers are finite, loaded waypoints build a trajectory or refuse to.

use fuzzing::{config, mutated_text, names_a_place};
use proptest::prelude::*;

const VEHICLE: &str = uuv::REXROV2_TOML;
const CONTROLLER: &str = include_str!("../../../configs/controllers/eo-mpc1.toml");
const SITE: &str = include_str!("../../../configs/sites/blue-endeavour.toml");
const CAMPAIGN: &str = include_str!("../../../configs/campaigns/default.toml");
const SCENARIO_SET: &str = include_str!("../../../configs/scenarios/study.toml");
const WAYPOINTS: &str = include_str!("../../../configs/trajectories/blue-endeavour.yaml");

/// A scenario with every optional part present, so that mutations reach each.
const SCENARIO: &str = r#"reference = { hold = { position = [33.75, 0.0, -5.0], yaw_deg = 10.0 } }
duration_s = 1.0
start = [33.75, 0.0, -5.0]
delay = "none"
idle_rate_hz = 5.0

[current]
speed_mps = 0.5
direction_deg = 90.0

[plant]
step_s = 0.002
thruster_lag = true
partial_submersion = true

[plant.noise]
seed = 1
position = 0.01
angle = 0.001
linear_velocity = 0.01
angular_velocity = 0.001

[faults.sensor]
seed = 2
loss_rate = 0.02
nan_fraction = 0.5
"#;

/// The keys a document has (each word before an `=`, or a `:` in YAML, and each table
/// name), for [`names_a_place`].
fn keys(text: &str) -> Vec<&str> {
    text.lines()
        .filter_map(|l| {
            let l = l.trim().trim_start_matches("- ");
            if let Some(table) = l.strip_prefix('[') {
                return Some(table.trim_matches(['[', ']']));
            }
            l.split_once(['=', ':']).map(|(k, _)| k.trim())
        })
        .filter(|k| !k.is_empty() && !k.starts_with('#'))
        .collect()
}

/// The error of a loader must say where the problem is.
fn check_error(kind: &str, base: &str, message: &str) -> Result<(), TestCaseError> {
    prop_assert!(
        names_a_place(message, &keys(base)),
        "{kind}: the error names no line or field: {message}"
    );
    Ok(())
}

/// What a loaded controller configuration promises: rates and horizons within their bounds.
fn usable(c: &mpc::ControllerConfig) -> Result<(), TestCaseError> {
    prop_assert!((mpc::config::MIN_RATE_HZ..=mpc::config::MAX_RATE_HZ).contains(&c.rate_hz));
    let h = &c.horizon;
    prop_assert!((1..=h.prediction).contains(&h.control), "{h:?}");
    prop_assert!(
        h.prediction <= mpc::formulation::MAX_STAGES && h.substeps <= mpc::formulation::MAX_STAGES
    );
    prop_assert!(c.interval().is_finite() && c.deadline_s() > 0.0);
    Ok(())
}

/// Every float of a TOML value is finite.
fn all_finite(v: &toml::Value) -> bool {
    match v {
        toml::Value::Float(f) => f.is_finite(),
        toml::Value::Array(a) => a.iter().all(all_finite),
        toml::Value::Table(t) => t.values().all(all_finite),
        _ => true,
    }
}

/// The first `n` waypoints of the Blue Endeavour file, so that edits hit a larger share.
fn few_waypoints(n: usize) -> &'static str {
    let mut out = String::new();
    let mut seen = 0;
    for line in WAYPOINTS.lines() {
        if line.starts_with("- point") {
            seen += 1;
            if seen > n {
                break;
            }
        }
        out.push_str(line);
        out.push('\n');
    }
    Box::leak(out.into_boxed_str())
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn vehicle_files(text in mutated_text(VEHICLE, 3)) {
        if let Err(e) = uuv::VehicleParams::from_toml_str_named(&text, "v.toml") {
            check_error("vehicle", VEHICLE, &e.to_string())?;
        }
    }

    #[test]
    fn controller_files(text in mutated_text(CONTROLLER, 3)) {
        match mpc::ControllerConfig::from_toml_str(&text, "c.toml") {
            Ok(c) => usable(&c)?,
            Err(e) => check_error("controller", CONTROLLER, &e.to_string())?,
        }
    }

    /// `--set KEY=VALUE` with a key of the file (or a made-up one) and any value: refused with
    /// the key typed, or a usable configuration.
    #[test]
    fn controller_overrides(
        key in proptest::sample::select(keys(CONTROLLER).into_iter()
            .filter(|k| !k.contains(' ') && !k.starts_with('['))
            .chain(["horizon.nope", "solver", "a.b.c", ""])
            .collect::<Vec<_>>()),
        section in proptest::sample::select(vec!["", "horizon.", "weights.", "constraints.",
            "reference.", "solver.", "failure."]),
        value in prop_oneof![
            proptest::sample::select(fuzzing::NASTY_VALUES).prop_map(str::to_string),
            "[ -~]{0,6}",
        ],
    ) {
        let key = format!("{section}{key}");
        let set = format!("{key}={value}");
        match mpc::ControllerConfig::with_overrides(CONTROLLER, "c.toml", std::slice::from_ref(&set)) {
            Ok(c) => usable(&c)?,
            Err(e) => {
                let e = e.to_string();
                let first = key.split('.').next().unwrap_or_default();
                prop_assert!(
                    e.contains(&set) || e.contains(&format!("`{key}`")) || e.contains(first),
                    "--set {set}: the error does not name the key: {e}"
                );
            }
        }
    }

    #[test]
    fn scenario_files(text in mutated_text(SCENARIO, 3)) {
        match sim::scenario::Scenario::from_toml_str(&text, "s.toml") {
            Ok(s) => {
                let value: toml::Value = toml::from_str(&s.to_toml()).unwrap();
                prop_assert!(all_finite(&value), "a loaded scenario has a non-finite number:\n{text}");
            }
            Err(e) => check_error("scenario", SCENARIO, &e.to_string())?,
        }
    }

    #[test]
    fn site_files(text in mutated_text(SITE, 3)) {
        if let Err(e) = trajectory::Site::parse(&text, "site.toml") {
            check_error("site", SITE, &e.to_string())?;
        }
    }

    #[test]
    fn campaign_specs(text in mutated_text(CAMPAIGN, 3)) {
        if let Err(e) = sim::experiment::campaign::CampaignSpec::from_toml_str(&text, "spec.toml") {
            check_error("campaign", CAMPAIGN, &e.to_string())?;
        }
    }

    #[test]
    fn scenario_sets(text in mutated_text(SCENARIO_SET, 3)) {
        if let Err(e) = sim::experiment::ScenarioSet::from_toml_str(&text, "set.toml") {
            check_error("scenario set", SCENARIO_SET, &e.to_string())?;
        }
    }

    #[test]
    fn waypoint_files(text in mutated_text(few_waypoints(6), 3)) {
        match trajectory::WaypointSet::parse(&text, trajectory::FileFormat::Yaml, "w.yaml") {
            Ok(set) => {
                let _ = trajectory::Trajectory::new(&set, &trajectory::TrajectoryOptions::default());
            }
            Err(e) => check_error("waypoints", WAYPOINTS, &e.to_string())?,
        }
    }
}
