//! Every `rosmsg` decoder on random bytes and on mutated valid payloads: it returns a value
//! or an error, never panics (a panic fails the property), and whatever it decodes encodes
//! and decodes again to the same bytes; random valid messages round-trip exactly. The state
//! conversion of a decoded Odometry never panics either.

use fuzzing::{config, mutated_bytes};
use proptest::prelude::*;
use proptest::test_runner::TestRunner;
use rosmsg::*;

/// A valid message of every type, with some content.
fn samples() -> (Odometry, DiagnosticArray, Path, TFMessage) {
    let stamp = Time {
        sec: 1_714_564_800,
        nanosec: 5,
    };
    let state = [
        1.0, -2.0, -3.0, 0.1, 0.2, 3.0, 0.5, 0.0, -0.1, 0.01, 0.02, 0.03,
    ];
    let odom = odometry_from_state(stamp, "world", "rexrov2/base_link", &state);
    let mut status = DiagnosticStatus::new(Level::Warn, "rexrov2/eompc: controller", "ok", "r");
    status.push("iterations", 3);
    status.push("solve_time_us", 1234.5);
    let diag = DiagnosticArray {
        header: Header::new(stamp, ""),
        status: vec![status.clone(), status],
    };
    let pose = PoseStamped {
        header: Header::new(stamp, "world"),
        pose: odom.pose.pose.clone(),
    };
    let path = Path {
        header: Header::new(stamp, "world"),
        poses: vec![pose.clone(), pose],
    };
    let tf = TFMessage {
        transforms: vec![TransformStamped {
            header: Header::new(stamp, "world"),
            child_frame_id: "rexrov2/base_link".into(),
            transform: Transform {
                translation: Vector3::from_array([1.0, 2.0, 3.0]),
                rotation: odom.pose.pose.orientation,
            },
        }],
    };
    (odom, diag, path, tf)
}

/// Decode `bytes` as `M`; if that works, re-encoding is stable.
fn decodes_or_refuses<M: Message>(bytes: &[u8]) -> Result<(), TestCaseError> {
    if let Ok(msg) = M::from_cdr(bytes) {
        let once = msg.to_cdr();
        let again = M::from_cdr(&once).map_err(|e| {
            TestCaseError::fail(format!("{}: re-decoding failed: {e}", M::TYPE_NAME))
        })?;
        prop_assert_eq!(again.to_cdr(), once, "{} is not stable", M::TYPE_NAME);
    }
    Ok(())
}

/// Run `check` on random bytes and on mutations of `valid`'s payload.
fn fuzz<M: Message>(valid: &M) {
    let mut runner = TestRunner::new(config(256));
    let random = proptest::collection::vec(any::<u8>(), 0..256).prop_map(|mut b| {
        // Half the cases get a valid header, so the fields are reached.
        if b.len() > 4 && b[0] % 2 == 0 {
            b[..4].copy_from_slice(&[0, 1, 0, 0]);
        }
        b
    });
    runner
        .run(&random, |bytes| decodes_or_refuses::<M>(&bytes))
        .unwrap_or_else(|e| panic!("{}: {e}", M::TYPE_NAME));
    let mut runner = TestRunner::new(config(256));
    runner
        .run(&mutated_bytes(valid.to_cdr()), |bytes| {
            decodes_or_refuses::<M>(&bytes)
        })
        .unwrap_or_else(|e| panic!("{} mutated: {e}", M::TYPE_NAME));
}

#[test]
fn every_decoder_refuses_or_decodes_random_and_mutated_payloads() {
    let (odom, diag, path, tf) = samples();
    let status = diag.status[0].clone();
    fuzz(&odom.header.stamp);
    fuzz(&odom.header);
    fuzz(&Empty::default());
    fuzz(&Float64MultiArray::vector("thrust_n", &[1.0, -2.0, 3.0]));
    fuzz(&Float64MultiArray::vector("thrust_n", &[1.0]).layout);
    fuzz(&MultiArrayDimension::default());
    fuzz(&FloatStamped::default());
    fuzz(&odom.pose.pose.position);
    fuzz(&Vector3::from_array([1.0, 2.0, 3.0]));
    fuzz(&odom.pose.pose.orientation);
    fuzz(&odom.pose.pose);
    fuzz(&odom.twist.twist);
    fuzz(&Wrench::default());
    fuzz(&WrenchStamped::default());
    fuzz(&odom.pose);
    fuzz(&odom.twist);
    fuzz(&odom);
    fuzz(&status.values[0]);
    fuzz(&status);
    fuzz(&diag);
    fuzz(&path.poses[0]);
    fuzz(&tf.transforms[0].transform);
    fuzz(&tf.transforms[0]);
    fuzz(&path);
    fuzz(&tf);
}

fn float() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => any::<f64>(),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(-0.0),
    ]
}

proptest! {
    #![proptest_config(config(256))]

    /// A random Odometry encodes and decodes to the same bytes, and its state conversion
    /// returns a state or an error without panicking.
    #[test]
    fn random_odometry_round_trips(
        sec in any::<i32>(),
        nanosec in any::<u32>(),
        frame in "\\PC{0,12}",
        child in "\\PC{0,12}",
        values in proptest::collection::vec(float(), 13),
        previous_yaw in proptest::option::of(float()),
        tolerance in float(),
    ) {
        let state: [f64; 12] = values[..12].try_into().unwrap();
        let mut odom = odometry_from_state(Time { sec, nanosec }, &frame, &child, &state);
        odom.pose.pose.orientation.w = values[12];
        let bytes = odom.to_cdr();
        let back = Odometry::from_cdr(&bytes).expect("a valid payload decodes");
        prop_assert_eq!(back.to_cdr(), bytes);
        let _ = state_from_odometry(&back, previous_yaw, tolerance);
    }

    /// A random diagnostics message round-trips (strings of any Unicode, any count).
    #[test]
    fn random_diagnostics_round_trip(
        level in any::<u8>(),
        texts in proptest::collection::vec("\\PC{0,16}", 4),
        values in proptest::collection::vec(("\\PC{0,8}", "\\PC{0,8}"), 0..6),
    ) {
        let mut s = DiagnosticStatus::new(Level::Ok, &texts[0], texts[1].clone(), &texts[2]);
        s.level = level;
        for (k, v) in &values {
            s.push(k, v);
        }
        let msg = DiagnosticArray { header: Header::new(Time::default(), &texts[3]), status: vec![s] };
        prop_assert_eq!(DiagnosticArray::from_cdr(&msg.to_cdr()).unwrap(), msg);
    }
}
