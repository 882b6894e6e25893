//! Vehicle parameter files: the preset loads, bad files give errors that name the field.

use uuv::{ParamsError, VehicleParams, REXROV2_TOML};

fn load_edited(edit: impl Fn(&str) -> String) -> Result<VehicleParams, ParamsError> {
    VehicleParams::from_toml_str_named(&edit(REXROV2_TOML), "test.toml")
}

fn assert_names(err: ParamsError, words: &[&str]) {
    let msg = err.to_string();
    for w in words {
        assert!(msg.contains(w), "error {msg:?} does not mention {w:?}");
    }
}

#[test]
fn preset_loads_with_the_spec_values() {
    let p = VehicleParams::rexrov2().unwrap();
    assert_eq!(p.rigid_body.mass, 1862.87);
    assert_eq!(p.rigid_body.inertia[0][2], -33.41);
    assert_eq!(p.hydrostatics.center_of_buoyancy, [0.0, 0.0, 0.3]);
    assert_eq!(p.thrusters.max_thrust, 1540.0);
    assert_eq!(p.thrusters.rotor_coefficient, 0.026546960744430276);
    // FRD → FLU: (1,2) couples u with v: sign flipped; (2,3) couples v and w: kept
    assert_eq!(p.hydrodynamics.added_mass[0][1], 6.8773);
    assert_eq!(p.hydrodynamics.added_mass[1][2], 51.29);
    assert_eq!(p.hydrodynamics.added_mass[0][3], 8.5426);
    assert_eq!(p.hydrodynamics.added_mass[0][0], 779.79);
}

#[test]
fn serde_round_trip_and_file_loading() {
    let p = VehicleParams::rexrov2().unwrap();
    let text = toml::to_string(&p).unwrap();
    let back = VehicleParams::from_toml_str(&text).unwrap();
    assert_eq!(p, back);
    let dir = std::env::temp_dir().join(format!("uuv-params-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("v.toml");
    std::fs::write(&file, &text).unwrap();
    assert_eq!(VehicleParams::from_toml_file(&file).unwrap(), p);
    let missing = VehicleParams::from_toml_file(dir.join("nope.toml")).unwrap_err();
    assert!(matches!(missing, ParamsError::Read { .. }));
    assert_names(missing, &["nope.toml"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn missing_mass_is_named() {
    let err = load_edited(|t| t.replace("mass = 1862.87", "")).unwrap_err();
    assert!(matches!(err, ParamsError::Parse { .. }));
    assert_names(err, &["test.toml", "mass"]);
}

#[test]
fn negative_mass_is_named() {
    let err = load_edited(|t| t.replace("mass = 1862.87", "mass = -1862.87")).unwrap_err();
    assert!(matches!(&err, ParamsError::Invalid { field, .. } if field == "rigid_body.mass"));
    assert_names(err, &["test.toml", "rigid_body.mass", "-1862.87"]);
}

#[test]
fn non_square_matrix_is_named() {
    let err = load_edited(|t| t.replace("[-33.41, -2.6, 691.23],", "[-33.41, -2.6],")).unwrap_err();
    assert!(matches!(&err, ParamsError::Invalid { field, .. } if field == "rigid_body.inertia"));
    assert_names(err, &["rigid_body.inertia", "3x3"]);
    let err = load_edited(|t| t.replace("  [0.4878, 0.0, 0.3312, 0.3312, -0.7639, 0.7639],\n", ""))
        .unwrap_err();
    assert_names(err, &["thrusters.allocation", "6x6"]);
}

#[test]
fn unknown_key_is_named() {
    let err = load_edited(|t| t.replace("[dimensions]", "[dimensions]\ncolour = 3.0")).unwrap_err();
    assert!(matches!(err, ParamsError::Parse { .. }));
    assert_names(err, &["test.toml", "colour"]);
}

#[test]
fn other_bad_values_are_named() {
    let err = load_edited(|t| t.replace("linear_damping = [74.82", "linear_damping = [-74.82"))
        .unwrap_err();
    assert_names(err, &["hydrodynamics.linear_damping"]);
    let err =
        load_edited(|t| t.replace("[-1.44, 794.20, -2.6]", "[-1.44, 794.20, 2.6]")).unwrap_err();
    assert_names(err, &["rigid_body.inertia", "symmetric"]);
    let err =
        load_edited(|t| t.replace("time_constant = 0.05", "time_constant = 0.0")).unwrap_err();
    assert_names(err, &["thrusters.time_constant"]);
    let err =
        load_edited(|t| t.replace("added_mass_frame = \"frd\"", "added_mass_frame = \"ned\""))
            .unwrap_err();
    assert_names(err, &["added_mass_frame"]);
    // edited after loading: validate() catches it, Model refuses it
    let mut p = VehicleParams::rexrov2().unwrap();
    p.rigid_body.mass = f64::NAN;
    assert!(p.validate().is_err());
    assert!(uuv::Model::plant(&p).is_err());
}
