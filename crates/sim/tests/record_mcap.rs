//! The MCAP recorder, read back with the `mcap` crate: profile, channels, `ros2msg` schemas,
//! CDR messages that decode to what was recorded, and no file left behind on failure.

use rosmsg::{
    state_from_odometry, DiagnosticArray, Float64MultiArray, FloatStamped, Message, Odometry,
};
use sim::record::{CycleDiagnostics, McapRecorder, RecordError, RecorderOptions};
use std::collections::BTreeMap;
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eompc-mcap-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join("run.mcap")
}

fn state(t: f64) -> [f64; 12] {
    [
        33.75 + t,
        0.1 * t,
        -1.0,
        0.0,
        0.01,
        3.0 + t,
        0.28,
        0.0,
        0.0,
        0.0,
        0.0,
        0.1,
    ]
}

#[test]
fn recording_reads_back_as_ros2_mcap() {
    let path = temp("read-back");
    let mut rec = McapRecorder::create(&path).unwrap();
    let c_t = RecorderOptions::default().rotor_coefficient.unwrap();
    for k in 0..5 {
        let t = 0.2 * k as f64;
        rec.record_odometry(t, &state(t)).unwrap();
        rec.record_reference(t, &state(t + 1.0)).unwrap();
        rec.record_thrust(t, &[100.0 * k as f64, -50.0, 0.0, 800.0, -800.0, 1.0])
            .unwrap();
        rec.record_diagnostics(
            t,
            &CycleDiagnostics {
                status: "solved".into(),
                iterations: 3 + k,
                solve_time_us: 1500.0,
                system_power_w: -12.5,
                thruster_power_w: 400.0,
                energy_wh: 0.01 * k as f64,
                ok: true,
            },
        )
        .unwrap();
    }
    let written = rec.finish().unwrap();
    assert_eq!(written, path);
    assert!(!path.with_file_name("run.mcap.partial").exists());

    let bytes = std::fs::read(&path).unwrap();
    let summary = mcap::Summary::read(&bytes)
        .unwrap()
        .expect("a summary section");
    let topics: BTreeMap<String, (String, String)> = summary
        .channels
        .values()
        .map(|c| {
            let s = c.schema.as_ref().expect("schema");
            assert_eq!(c.message_encoding, "cdr");
            assert_eq!(s.encoding, "ros2msg");
            assert!(c.metadata["offered_qos_profiles"].contains("reliability: 1"));
            (
                c.topic.clone(),
                (s.name.clone(), String::from_utf8(s.data.to_vec()).unwrap()),
            )
        })
        .collect();
    assert_eq!(topics.len(), 10);
    assert_eq!(topics["/rexrov2/pose_gt"].0, "nav_msgs/msg/Odometry");
    assert_eq!(topics["/rexrov2/pose_gt"].1, Odometry::definition());
    assert_eq!(
        topics["/rexrov2/thrusters/id_3/input"].0,
        FloatStamped::TYPE_NAME
    );
    assert_eq!(
        topics["/rexrov2/eompc/thrust"].1,
        Float64MultiArray::definition()
    );
    assert_eq!(
        topics["/rexrov2/eompc/diagnostics"].0,
        "diagnostic_msgs/msg/DiagnosticArray"
    );
    assert!(topics["/rexrov2/eompc/reference"]
        .1
        .contains("MSG: geometry_msgs/msg/Pose\n"));

    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let topic = m.channel.topic.clone();
        *counts.entry(topic.clone()).or_default() += 1;
        let k = (m.log_time as f64 * 1e-9 / 0.2).round() as usize;
        let t = 0.2 * k as f64;
        assert_eq!(m.log_time, (t * 1e9).round() as u64);
        match topic.as_str() {
            "/rexrov2/pose_gt" | "/rexrov2/eompc/reference" => {
                let odom = Odometry::from_cdr(&m.data).unwrap();
                assert_eq!(odom.header.frame_id, "world");
                assert_eq!(odom.child_frame_id, "rexrov2/base_link");
                let expected = if topic.ends_with("pose_gt") {
                    state(t)
                } else {
                    state(t + 1.0)
                };
                let back = state_from_odometry(&odom, Some(expected[5]), 1e-9)
                    .unwrap()
                    .state;
                for i in 0..12 {
                    assert!((back[i] - expected[i]).abs() < 1e-12, "{topic} {i}");
                }
            }
            "/rexrov2/eompc/thrust" => {
                let a = Float64MultiArray::from_cdr(&m.data).unwrap();
                assert_eq!(
                    a.data,
                    vec![100.0 * k as f64, -50.0, 0.0, 800.0, -800.0, 1.0]
                );
            }
            "/rexrov2/thrusters/id_4/input" => {
                let f = FloatStamped::from_cdr(&m.data).unwrap();
                assert!((c_t * f.data * f.data.abs() + 800.0).abs() < 1e-9);
                assert_eq!(f.header.stamp.nanos(), m.log_time as i64);
            }
            "/rexrov2/eompc/diagnostics" => {
                let d = DiagnosticArray::from_cdr(&m.data).unwrap();
                assert_eq!(
                    d.status[0].value("iterations"),
                    Some((3 + k).to_string().as_str())
                );
                assert_eq!(d.status[0].name, "rexrov2/eompc: controller");
            }
            _ => {}
        }
    }
    assert_eq!(counts.len(), 10);
    assert!(counts.values().all(|&n| n == 5), "{counts:?}");
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}

#[test]
fn dropping_the_recorder_finishes_the_file() {
    let path = temp("drop");
    {
        let mut rec = McapRecorder::create(&path).unwrap();
        rec.record_thrust(1.0, &[0.0; 6]).unwrap();
        assert!(!path.exists(), "the final name appears only when finished");
    }
    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(mcap::MessageStream::new(&bytes).unwrap().count(), 7);
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}

#[test]
fn bad_times_and_paths_are_errors() {
    let path = temp("errors");
    let mut rec = McapRecorder::create(&path).unwrap();
    assert!(matches!(
        rec.record_thrust(-1.0, &[0.0; 6]),
        Err(RecordError::BadTime { .. })
    ));
    assert!(matches!(
        rec.record_odometry(f64::NAN, &[0.0; 12]),
        Err(RecordError::BadTime { .. })
    ));
    drop(rec);
    let missing = path.parent().unwrap().join("no/such/dir/run.mcap");
    let err = McapRecorder::create(&missing).err().expect("an error");
    assert!(err.to_string().contains("no/such/dir"), "{err}");
    assert!(!missing.with_file_name("run.mcap.partial").exists());
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}
