//! `eompc simulate --mcap` writes a ROS 2 bag folder that `rosbags` (an independent
//! pure-Python rosbag2 reader) opens with every warning an error: topics, types and counts as
//! expected from the run, definitions as ROS 2 Jazzy's, and values equal to log.csv's
//! (`tests/interop/read_bag.py`).

use serde_json::{json, Value};
use std::process::Command;

#[path = "interop/python.rs"]
mod python;
use python::{python_with, root};

/// 2024-05-01T12:00:00Z.
const START_NS: u64 = 1_714_564_800_000_000_000;

#[test]
#[cfg_attr(
    not(feature = "interop"),
    ignore = "needs target/pyenv (scripts/setup-python.sh); scripts/test.sh runs it with --features interop"
)]
fn simulate_bag_reads_back_with_rosbags() {
    let Some(py) = python_with("bag_rosbags", &["rosbags.rosbag2", "rosbags.typesys"]) else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("eompc-bag-rosbags-{}", std::process::id()));
    let bag = dir.join("bag");
    let status = Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args(["simulate", "--controller", "eo-mpc1", "--duration", "2"])
        .args(["--start-time", "2024-05-01T12:00:00Z"])
        .arg("--out")
        .arg(&dir)
        .arg("--mcap")
        .arg(&bag)
        .status()
        .expect("run eompc simulate");
    assert!(status.success());
    assert!(bag.join("bag_0.mcap").is_file() && bag.join("metadata.yaml").is_file());
    assert!(!dir.join("bag.partial").exists());
    let metrics: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap();
    let steps = metrics["steps"].as_u64().unwrap();
    assert_eq!(steps, 10, "2 s at 5 Hz");

    // What eompc writes for a controller's run of `steps` control steps.
    let mut manifest = json!({
        "/rexrov2/pose_gt": ["nav_msgs/msg/Odometry", steps + 1],
        "/tf": ["tf2_msgs/msg/TFMessage", steps + 1],
        "/rexrov2/eompc/reference": ["nav_msgs/msg/Odometry", steps],
        "/rexrov2/eompc/path": ["nav_msgs/msg/Path", 1],
        "/rexrov2/eompc/thrust": ["std_msgs/msg/Float64MultiArray", steps],
        "/rexrov2/eompc/thruster_power": ["std_msgs/msg/Float64MultiArray", steps],
        "/rexrov2/eompc/tracking_error": ["std_msgs/msg/Float64MultiArray", steps],
        "/rexrov2/eompc/cycle": ["std_msgs/msg/Float64MultiArray", steps],
        "/rexrov2/eompc/diagnostics": ["diagnostic_msgs/msg/DiagnosticArray", steps],
    });
    for i in 0..6 {
        manifest[format!("/rexrov2/thrusters/id_{i}/input")] =
            json!(["uuv_gazebo_ros_plugins_msgs/msg/FloatStamped", steps]);
    }
    let manifest_path = dir.join("manifest.json");
    std::fs::write(&manifest_path, manifest.to_string()).unwrap();

    let out = Command::new(&py)
        .args(["-W", "error"])
        .arg(root().join("tests/interop/read_bag.py"))
        .arg(&bag)
        .arg(dir.join("log.csv"))
        .arg(&manifest_path)
        .arg(START_NS.to_string())
        .output()
        .expect("run read_bag.py");
    assert!(
        out.status.success(),
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let read: Value = serde_json::from_slice(&out.stdout).expect("JSON from read_bag.py");
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(read["start_time_ns"].as_u64(), Some(START_NS));
    assert_eq!(read["topics"].as_object().map(|t| t.len()), Some(15));
}
