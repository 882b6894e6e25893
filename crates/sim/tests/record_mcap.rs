//! The bag recorder, read back with the `mcap` crate: profile, channels, `ros2msg` schemas,
//! CDR messages that decode to what was recorded, `metadata.yaml` counting them, the start
//! time on the bag's clock, and nothing under the final name unless complete.

use rosmsg::{
    state_from_odometry, DiagnosticArray, Float64MultiArray, FloatStamped, Message, Odometry,
};
use sim::record::{CycleDiagnostics, McapRecorder, RecordError, RecorderOptions};
use std::collections::BTreeMap;
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eompc-mcap-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join("run")
}

/// The MCAP file of the bag folder `bag`.
fn mcap_bytes(bag: &std::path::Path) -> Vec<u8> {
    std::fs::read(bag.join("run_0.mcap")).unwrap()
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
    assert!(!path.with_file_name("run.partial").exists());

    let bytes = mcap_bytes(&path);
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
            assert!(c.metadata["offered_qos_profiles"].contains("reliability: reliable"));
            (
                c.topic.clone(),
                (s.name.clone(), String::from_utf8(s.data.to_vec()).unwrap()),
            )
        })
        .collect();
    assert_eq!(topics.len(), 15);
    assert_eq!(topics["/tf"].0, "tf2_msgs/msg/TFMessage");
    assert_eq!(topics["/rexrov2/eompc/path"].0, "nav_msgs/msg/Path");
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
    // The ten the test recorded on, and the cycle's numbers beside each diagnostics message.
    assert_eq!(counts.len(), 11);
    assert!(counts.values().all(|&n| n == 5), "{counts:?}");
    let yaml = std::fs::read_to_string(path.join("metadata.yaml")).unwrap();
    assert!(yaml.contains("  message_count: 55\n"), "{yaml}");
    assert!(yaml.contains("        name: \"/tf\"\n"), "{yaml}");
    assert!(
        yaml.contains("    nanoseconds: 800000000\n"),
        "0 to 0.8 s: {yaml}"
    );
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}

#[test]
fn a_recorder_dropped_unfinished_keeps_a_readable_partial_bag() {
    let path = temp("drop");
    {
        let mut rec = McapRecorder::create(&path).unwrap();
        rec.record_thrust(1.0, &[0.0; 6]).unwrap();
        assert!(!path.exists(), "the final name appears only when finished");
    }
    assert!(
        !path.exists(),
        "an unfinished bag never gets the final name"
    );
    let partial = path.with_file_name("run.partial");
    let bytes = mcap_bytes(&partial);
    assert_eq!(mcap::MessageStream::new(&bytes).unwrap().count(), 7);
    let yaml = std::fs::read_to_string(partial.join("metadata.yaml")).unwrap();
    assert!(yaml.contains("  message_count: 7\n"), "{yaml}");
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}

#[test]
fn the_start_time_offsets_log_times_and_stamps() {
    let path = temp("start");
    let start = 1_700_000_000_123_456_789;
    let options = RecorderOptions {
        start_time_ns: start,
        ..Default::default()
    };
    let mut rec = McapRecorder::create_with(&path, options).unwrap();
    rec.record_odometry(0.0, &state(0.0)).unwrap();
    rec.record_odometry(2.5, &state(2.5)).unwrap();
    rec.finish().unwrap();
    let bytes = mcap_bytes(&path);
    let times: Vec<(u64, i64)> = mcap::MessageStream::new(&bytes)
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            let odom = Odometry::from_cdr(&m.data).unwrap();
            (m.log_time, odom.header.stamp.nanos())
        })
        .collect();
    let end = start + 2_500_000_000;
    assert_eq!(times, vec![(start, start as i64), (end, end as i64)]);
    let yaml = std::fs::read_to_string(path.join("metadata.yaml")).unwrap();
    assert!(yaml.contains(&format!("nanoseconds_since_epoch: {start}\n")));
    assert!(yaml.contains("    nanoseconds: 2500000000\n"));
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}

#[test]
fn an_old_bag_is_replaced_and_anything_else_refused() {
    let path = temp("replace");
    for k in 0..2 {
        let mut rec = McapRecorder::create(&path).unwrap();
        for _ in 0..=k {
            rec.record_odometry(0.0, &state(0.0)).unwrap();
        }
        rec.finish().unwrap();
    }
    let yaml = std::fs::read_to_string(path.join("metadata.yaml")).unwrap();
    assert!(
        yaml.contains("  message_count: 2\n"),
        "the second bag: {yaml}"
    );
    let file = path.with_file_name("old.mcap");
    std::fs::write(&file, b"not a bag").unwrap();
    let err = McapRecorder::create(&file)
        .err()
        .expect("a file is not replaced");
    assert!(matches!(err, RecordError::NotABag { .. }), "{err}");
    let folder = path.with_file_name("notes");
    std::fs::create_dir_all(&folder).unwrap();
    std::fs::write(folder.join("keep.txt"), b"mine").unwrap();
    let err = McapRecorder::create(&folder)
        .err()
        .expect("a folder of other files");
    assert!(err.to_string().contains("without metadata.yaml"), "{err}");
    assert!(folder.join("keep.txt").exists());
    assert_eq!(std::fs::read(&file).unwrap(), b"not a bag");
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
    let missing = path.parent().unwrap().join("no/such/dir/run");
    let err = McapRecorder::create(&missing).err().expect("an error");
    assert!(err.to_string().contains("no/such/dir"), "{err}");
    assert!(!missing.with_file_name("run.partial").exists());
    let late = RecorderOptions {
        start_time_ns: u64::MAX,
        ..Default::default()
    };
    let err = McapRecorder::create_with(&missing, late)
        .err()
        .expect("2038");
    assert!(matches!(err, RecordError::BadStartTime { .. }), "{err}");
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}
