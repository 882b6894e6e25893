//! rosmsg's CDR against bytes computed by hand from the XCDR1 rules (alignment counted after
//! the 4-byte encapsulation header, strings with length-including-NUL, no length on fixed
//! arrays), and round trips of every type.

use rosmsg::*;

fn f64le(v: f64) -> [u8; 8] {
    v.to_le_bytes()
}

#[test]
fn float_stamped_matches_hand_computed_bytes() {
    let msg = FloatStamped {
        header: Header::new(Time { sec: 1, nanosec: 2 }, "ab"),
        data: 0.5,
    };
    let mut expected = vec![0x00, 0x01, 0x00, 0x00]; // CDR_LE, options 0
    expected.extend([1, 0, 0, 0]); // sec @0
    expected.extend([2, 0, 0, 0]); // nanosec @4
    expected.extend([3, 0, 0, 0]); // frame_id length 2 + NUL @8
    expected.extend([b'a', b'b', 0]); // @12..15
    expected.push(0); // pad 15 -> 16 for the double
    expected.extend([0, 0, 0, 0, 0, 0, 0xE0, 0x3F]); // 0.5 @16
    assert_eq!(msg.to_cdr(), expected);
    assert_eq!(FloatStamped::from_cdr(&expected).unwrap(), msg);
}

#[test]
fn empty_string_is_length_one_and_nul() {
    let msg = Header::new(
        Time {
            sec: -1,
            nanosec: 7,
        },
        "",
    );
    assert_eq!(
        msg.to_cdr(),
        vec![0, 1, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 7, 0, 0, 0, 1, 0, 0, 0, 0]
    );
}

#[test]
fn empty_message_is_one_byte() {
    assert_eq!(Empty::default().to_cdr(), vec![0, 1, 0, 0, 0]);
}

#[test]
fn odometry_layout_has_no_length_on_covariances() {
    let mut state = [0.0; 12];
    for (i, s) in state.iter_mut().enumerate() {
        *s = 0.1 * (i as f64 + 1.0);
    }
    let mut msg = odometry_from_state(Time { sec: 5, nanosec: 0 }, "world", "base_link", &state);
    msg.pose.covariance[0] = 11.0;
    msg.pose.covariance[35] = 12.0;
    msg.twist.covariance[35] = 13.0;
    let bytes = msg.to_cdr();
    let body = &bytes[4..];
    // stamp 0..8; "world" length 6 @8, text @12..18; child length @20 (aligned from 18),
    // "base_link" + NUL @24..34; position x aligned to 40.
    assert_eq!(&body[8..12], &[6, 0, 0, 0]);
    assert_eq!(&body[12..18], b"world\0");
    assert_eq!(&body[20..24], &[10, 0, 0, 0]);
    assert_eq!(&body[24..34], b"base_link\0");
    assert_eq!(&body[40..48], &f64le(state[0]));
    let orientation = quaternion_from_euler([state[3], state[4], state[5]]);
    assert_eq!(&body[64..72], &f64le(orientation.x));
    assert_eq!(&body[88..96], &f64le(orientation.w));
    // The pose covariance follows at once: 36 doubles, no count.
    assert_eq!(&body[96..104], &f64le(11.0));
    assert_eq!(&body[96 + 35 * 8..96 + 36 * 8], &f64le(12.0));
    // Twist at 384: linear u @384, angular r @424, covariance 432..720.
    assert_eq!(&body[384..392], &f64le(state[6]));
    assert_eq!(&body[424..432], &f64le(state[11]));
    assert_eq!(&body[712..720], &f64le(13.0));
    assert_eq!(body.len(), 720);
    assert_eq!(Odometry::from_cdr(&bytes).unwrap(), msg);
}

#[test]
fn float64_multi_array_matches_hand_computed_bytes() {
    let msg = Float64MultiArray::vector("t", &[1.0, -2.0]);
    let mut expected = vec![0, 1, 0, 0];
    expected.extend([1, 0, 0, 0]); // one dimension @0
    expected.extend([2, 0, 0, 0, b't', 0]); // label @4..10
    expected.extend([0, 0]); // pad to 12
    expected.extend([2, 0, 0, 0]); // size @12
    expected.extend([2, 0, 0, 0]); // stride @16
    expected.extend([0, 0, 0, 0]); // data_offset @20
    expected.extend([2, 0, 0, 0]); // data count @24
    expected.extend(f64le(1.0)); // @28 -> aligned to 32
    let mut with_pad = expected[..32].to_vec();
    with_pad.extend([0, 0, 0, 0]);
    with_pad.extend(f64le(1.0));
    with_pad.extend(f64le(-2.0));
    assert_eq!(msg.to_cdr(), with_pad);
}

#[test]
fn diagnostic_array_matches_hand_computed_bytes() {
    let mut status = DiagnosticStatus::new(Level::Warn, "n", "m", "");
    status.push("k", "v");
    let msg = DiagnosticArray {
        header: Header::new(Time { sec: 0, nanosec: 0 }, ""),
        status: vec![status],
    };
    let mut e = vec![0, 1, 0, 0];
    e.extend([0; 8]); // stamp @0
    e.extend([1, 0, 0, 0, 0]); // frame_id "" @8..13
    e.extend([0, 0, 0]); // pad to 16
    e.extend([1, 0, 0, 0]); // one status @16
    e.push(1); // level WARN @20
    e.extend([0, 0, 0]); // pad to 24
    e.extend([2, 0, 0, 0, b'n', 0]); // name @24..30
    e.extend([0, 0]); // pad to 32
    e.extend([2, 0, 0, 0, b'm', 0]); // message @32..38
    e.extend([0, 0]); // pad to 40
    e.extend([1, 0, 0, 0, 0]); // hardware_id "" @40..45
    e.extend([0, 0, 0]); // pad to 48
    e.extend([1, 0, 0, 0]); // one value @48
    e.extend([2, 0, 0, 0, b'k', 0, 0, 0]); // key @52..58, pad to 60
    e.extend([2, 0, 0, 0, b'v', 0]); // value @60..66
    assert_eq!(msg.to_cdr(), e);
    assert_eq!(DiagnosticArray::from_cdr(&e).unwrap(), msg);
}

#[test]
fn wrench_stamped_round_trips() {
    let msg = WrenchStamped {
        header: Header::new(
            Time {
                sec: 3,
                nanosec: 999_999_999,
            },
            "rexrov2/base_link",
        ),
        wrench: Wrench {
            force: Vector3::from_array([1.0, -2.5, 3e3]),
            torque: Vector3::from_array([-0.0, f64::MIN_POSITIVE, 7.25]),
        },
    };
    let bytes = msg.to_cdr();
    // header 8 + 4 + 18 = 30 -> 32, then six doubles.
    assert_eq!(bytes.len(), 4 + 32 + 48);
    assert_eq!(WrenchStamped::from_cdr(&bytes).unwrap(), msg);
}

#[test]
fn big_endian_payloads_decode() {
    let mut be = vec![0, 0, 0, 0];
    be.extend(1i32.to_be_bytes());
    be.extend(2u32.to_be_bytes());
    be.extend(1u32.to_be_bytes());
    be.push(0);
    be.extend([0, 0, 0]);
    be.extend(0.25f64.to_be_bytes());
    let msg = FloatStamped::from_cdr(&be).unwrap();
    assert_eq!(msg.header.stamp, Time { sec: 1, nanosec: 2 });
    assert_eq!(msg.data, 0.25);
}

#[test]
fn time_conversions() {
    assert_eq!(
        Time::from_seconds(1.5),
        Time {
            sec: 1,
            nanosec: 500_000_000
        }
    );
    assert_eq!(
        Time::from_seconds(-0.25),
        Time {
            sec: -1,
            nanosec: 750_000_000
        }
    );
    assert_eq!(Time::from_nanos(-1_250_000_000).seconds(), -1.25);
    assert_eq!(Time::from_seconds(f64::NAN), Time::default());
    assert_eq!(Time::from_seconds(1e30).sec, i32::MAX);
    assert_eq!(Time { sec: 2, nanosec: 5 }.nanos(), 2_000_000_005);
}
