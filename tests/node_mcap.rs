//! `eompc simulate --mcap` read back by the MCAP project's own Python reader and ROS 2 CDR
//! decoder (what Foxglove's ROS 2 support does), independent of eompc's codec: the profile,
//! topics, schemas, counts, and values against the run's metrics.json.

use serde_json::Value;
use std::process::Command;

#[path = "interop/python.rs"]
mod python;
use python::{python_with, root};

#[test]
fn simulate_mcap_decodes_with_the_mcap_projects_ros2_reader() {
    let Some(py) = python_with("node_mcap", &["mcap.reader", "mcap_ros2.decoder"]) else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("eompc-node-mcap-{}", std::process::id()));
    let bag = dir.join("bag");
    let status = Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args([
            "simulate",
            "--controller",
            "idle",
            "--duration",
            "3",
            "--log-rate",
            "10",
        ])
        .arg("--out")
        .arg(&dir)
        .arg("--mcap")
        .arg(&bag)
        .args(["--start-time", "0"])
        .status()
        .expect("run eompc simulate");
    assert!(status.success());
    let metrics: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap();
    let out = Command::new(&py)
        .arg(root().join("tests/interop/read_mcap.py"))
        .arg(bag.join("bag_0.mcap"))
        .output()
        .expect("run read_mcap.py");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read: Value = serde_json::from_slice(&out.stdout).expect("JSON from read_mcap.py");
    let _ = std::fs::remove_dir_all(&dir);

    assert_eq!(read["profile"], "ros2");
    // A state per control step and the state at the end; a command per control step.
    let steps = metrics["steps"].as_u64().unwrap();
    assert_eq!(steps, 30, "3 s at 10 Hz");
    let pose = &read["/rexrov2/pose_gt"];
    assert_eq!(pose["schema"], "nav_msgs/msg/Odometry");
    assert_eq!(pose["count"].as_u64(), Some(steps + 1));
    assert_eq!(pose["last"]["frame_id"], "world");
    let last: Vec<f64> = pose["last"]["position"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let final_state = metrics["final_state"].as_array().unwrap();
    for i in 0..3 {
        assert_eq!(last[i], final_state[i].as_f64().unwrap(), "position {i}");
    }
    assert_eq!(pose["last_log_time"].as_u64(), Some(3_000_000_000));
    for i in 0..6 {
        let t = &read[format!("/rexrov2/thrusters/id_{i}/input").as_str()];
        assert_eq!(t["schema"], "uuv_gazebo_ros_plugins_msgs/msg/FloatStamped");
        assert_eq!(t["count"].as_u64(), Some(steps));
        assert_eq!(
            t["last"]["data"].as_f64(),
            Some(0.0),
            "idle: zero rotor speed"
        );
    }
    assert_eq!(read["/rexrov2/eompc/thrust"]["first"]["label"], "thrust_n");
}
