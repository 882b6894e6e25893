//! Waypoint files: UUV Simulator's YAML, bare lists, TOML, and errors that name the file,
//! the waypoint index and the field.

use std::path::Path;
use trajectory::{FileFormat, Frame, WaypointError, WaypointProblem, WaypointSet};

const UUV_EXAMPLE: &str = "\
inertial_frame_id: world
waypoints:
  - point: [0, 0, -22]
    max_forward_speed: 0.4
    heading: 0
    use_fixed_heading: False
  - point: [50, 0, -25]
    max_forward_speed: 0.4
    heading: 0.5
    use_fixed_heading: True
  - point: [50, 50, -28]
    max_forward_speed: 0.3
    heading: 0
    use_fixed_heading: False
";

fn yaml(text: &str) -> Result<WaypointSet, WaypointError> {
    WaypointSet::parse(text, FileFormat::Yaml, "wp.yaml")
}

fn toml(text: &str) -> Result<WaypointSet, WaypointError> {
    WaypointSet::parse(text, FileFormat::Toml, "wp.toml")
}

fn field_error(err: WaypointError) -> (usize, String) {
    match err.problem {
        WaypointProblem::Field { index, field, .. } => (index, field),
        other => panic!("expected a field error, got {other:?}"),
    }
}

#[test]
fn reads_uuv_simulator_yaml() {
    let set = yaml(UUV_EXAMPLE).unwrap();
    assert_eq!(set.frame(), Frame::World);
    assert_eq!(set.len(), 3);
    let w = set.waypoints();
    assert_eq!(w[0].point, [0.0, 0.0, -22.0]);
    assert_eq!(w[1].point, [50.0, 0.0, -25.0]);
    assert_eq!(w[1].heading, 0.5);
    assert!(w[1].use_fixed_heading);
    assert_eq!(w[2].max_forward_speed, 0.3);
}

#[test]
fn accepts_a_bare_list_as_world() {
    let set = yaml("- point: [1, 2, -3]\n  max_forward_speed: 0.2\n- point: [4, 5, -6]\n  max_forward_speed: 0.2\n").unwrap();
    assert_eq!(set.frame(), Frame::World);
    assert_eq!(set.points(), vec![[1.0, 2.0, -3.0], [4.0, 5.0, -6.0]]);
    // heading and use_fixed_heading default to 0 and false
    assert_eq!(set.waypoints()[0].heading, 0.0);
    assert!(!set.waypoints()[0].use_fixed_heading);
}

#[test]
fn toml_and_yaml_describe_the_same_set() {
    let from_yaml = yaml(UUV_EXAMPLE).unwrap();
    let from_toml = toml(&from_yaml.to_toml("header")).unwrap();
    assert_eq!(from_toml, from_yaml);
    let again = yaml(&from_yaml.to_yaml("a header\nof two lines")).unwrap();
    assert_eq!(again, from_yaml);
    let hand_written = "\
inertial_frame_id = \"world\"
[[waypoints]]
point = [0, 0, -22]
max_forward_speed = 0.4
[[waypoints]]
point = [50.0, 0.0, -25.0]
max_forward_speed = 0.4
heading = 0.5
use_fixed_heading = true
[[waypoints]]
point = [50, 50, -28]
max_forward_speed = 0.3
";
    assert_eq!(toml(hand_written).unwrap(), from_yaml);
}

#[test]
fn world_ned_converts_to_z_up() {
    let set = yaml("inertial_frame_id: world_ned\nwaypoints:\n- point: [1, 2, 3]\n  max_forward_speed: 0.2\n  heading: 0.25\n- point: [4, 5, 6]\n  max_forward_speed: 0.2\n").unwrap();
    assert_eq!(set.frame(), Frame::WorldNed);
    let world = set.to_world();
    assert_eq!(world.frame(), Frame::World);
    assert_eq!(world.points(), vec![[1.0, -2.0, -3.0], [4.0, -5.0, -6.0]]);
    assert_eq!(world.waypoints()[0].heading, -0.25);
}

#[test]
fn a_missing_field_names_index_and_field() {
    let err = yaml("waypoints:\n- point: [0, 0, -1]\n  max_forward_speed: 0.2\n- point: [1, 0, -1]\n  max_forward_speed: 0.2\n- point: [2, 0, -1]\n").unwrap_err();
    let text = err.to_string();
    assert_eq!(field_error(err), (2, "max_forward_speed".to_string()));
    assert!(
        text.starts_with("wp.yaml: waypoints[2].max_forward_speed"),
        "{text}"
    );
}

#[test]
fn bad_values_name_index_and_field() {
    let cases = [
        ("- point: [0, 0]\n  max_forward_speed: 0.2\n", (0, "point")),
        ("- point: [0, 0, x]\n  max_forward_speed: 0.2\n", (0, "point")),
        ("- point: [0, 0, -1]\n  max_forward_speed: 0.2\n- point: [1, 0, -1]\n  max_forward_speed: -0.2\n", (1, "max_forward_speed")),
        ("- point: [0, 0, -1]\n  max_forward_speed: fast\n", (0, "max_forward_speed")),
        ("- point: [0, 0, -1]\n  max_forward_speed: 0.2\n  heading: north\n", (0, "heading")),
        ("- point: [0, 0, -1]\n  max_forward_speed: 0.2\n  use_fixed_heading: 3\n", (0, "use_fixed_heading")),
        ("- point: [0, 0, -1]\n  max_forward_speed: 0.2\n  max_speed: 0.3\n", (0, "max_speed")),
    ];
    for (text, (index, field)) in cases {
        let err = yaml(text).unwrap_err();
        let message = err.to_string();
        assert_eq!(field_error(err), (index, field.to_string()), "{text}");
        assert!(
            message.contains(&format!("waypoints[{index}].{field}")),
            "{message}"
        );
    }
}

#[test]
fn toml_errors_name_index_and_field_too() {
    let err = toml("[[waypoints]]\npoint = [0, 0, -1]\nmax_forward_speed = 0.2\n[[waypoints]]\npoint = [1, 0]\nmax_forward_speed = 0.2\n").unwrap_err();
    assert_eq!(err.file, "wp.toml");
    assert_eq!(field_error(err), (1, "point".to_string()));
}

#[test]
fn a_repeated_consecutive_point_is_rejected() {
    let err = yaml("- point: [0, 0, -1]\n  max_forward_speed: 0.2\n- point: [1, 0, -1]\n  max_forward_speed: 0.2\n- point: [1, 0, -1]\n  max_forward_speed: 0.3\n").unwrap_err();
    assert_eq!(err.file, "wp.yaml");
    assert!(
        matches!(err.problem, WaypointProblem::Repeated { index: 2, .. }),
        "{err:?}"
    );
    assert!(err.to_string().contains("waypoints[2].point"));
    // The same point again later (not consecutive) is allowed, as in UUV Simulator.
    assert!(yaml("- point: [0, 0, -1]\n  max_forward_speed: 0.2\n- point: [1, 0, -1]\n  max_forward_speed: 0.2\n- point: [0, 0, -1]\n  max_forward_speed: 0.2\n").is_ok());
}

#[test]
fn layout_syntax_and_frame_errors() {
    for (text, needle) in [
        ("inertial_frame_id: world\n", "missing key `waypoints`"),
        ("waypoints: 3\n", "waypoints: expected a list"),
        (
            "inertial_frame_id: mars\nwaypoints: []\n",
            "inertial_frame_id",
        ),
        (
            "frame: world\nwaypoints: []\n",
            "unknown top-level key `frame`",
        ),
        ("- [0, 0, -1]\n", "waypoints[0]"),
        ("42\n", "expected a list of waypoints"),
    ] {
        let err = yaml(text).unwrap_err();
        assert!(
            matches!(err.problem, WaypointProblem::Layout(_)),
            "{text}: {err:?}"
        );
        assert!(err.to_string().contains(needle), "{text}: {err}");
    }
    let err = yaml("waypoints: [\n").unwrap_err();
    assert!(matches!(err.problem, WaypointProblem::Syntax(_)), "{err:?}");
    let err = toml("waypoints = [[\n").unwrap_err();
    assert!(matches!(err.problem, WaypointProblem::Syntax(_)), "{err:?}");
}

#[test]
fn files_are_read_by_extension_and_errors_name_them() {
    let dir = std::env::temp_dir().join(format!("trajectory-wp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let yaml_path = dir.join("route.yml");
    std::fs::write(&yaml_path, UUV_EXAMPLE).unwrap();
    assert_eq!(WaypointSet::from_path(&yaml_path).unwrap().len(), 3);
    let toml_path = dir.join("route.toml");
    std::fs::write(&toml_path, yaml(UUV_EXAMPLE).unwrap().to_toml("")).unwrap();
    assert_eq!(WaypointSet::from_path(&toml_path).unwrap().len(), 3);

    let bad = dir.join("bad.yaml");
    std::fs::write(&bad, "- point: [0, 0, -1]\n").unwrap();
    let err = WaypointSet::from_path(&bad).unwrap_err();
    assert_eq!(err.file, bad.display().to_string());
    assert!(
        err.to_string()
            .contains("bad.yaml: waypoints[0].max_forward_speed"),
        "{err}"
    );

    let missing = WaypointSet::from_path(&dir.join("nope.yaml")).unwrap_err();
    assert!(matches!(missing.problem, WaypointProblem::Read(_)));
    assert!(missing.to_string().contains("nope.yaml"));
    let unknown = WaypointSet::from_path(Path::new("route.json")).unwrap_err();
    assert_eq!(unknown.problem, WaypointProblem::Format);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A YAML error says where (found by `crates/fuzzing`: a control character gave no line).
#[test]
fn yaml_syntax_errors_give_a_line_or_say_the_whole_file() {
    let e = yaml("inertial_frame_id: world\nwaypoints:\n- point: [1, 2, 3]\x07\n").unwrap_err();
    assert!(e.to_string().contains("line "), "{e}");
    let e = yaml("\u{86}inertial_frame_id: world\n").unwrap_err();
    assert!(e.to_string().contains("line 1"), "{e}");
    let e = yaml("a: 1\n---\nb: 2\n").unwrap_err();
    assert!(e.to_string().contains("the file as a whole"), "{e}");
}
