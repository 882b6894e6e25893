//! Bad payloads give errors that say what is wrong, never a panic or a huge allocation.

use rosmsg::*;

fn sample_odometry() -> Odometry {
    let state = [
        1.0, 2.0, -3.0, 0.1, -0.2, 3.0, 0.5, 0.0, -0.1, 0.01, 0.02, 0.03,
    ];
    odometry_from_state(
        Time { sec: 9, nanosec: 1 },
        "world",
        "rexrov2/base_link",
        &state,
    )
}

fn fails_on_every_prefix<M: Message>(msg: &M) {
    let full = msg.to_cdr();
    for len in 0..full.len() {
        assert!(
            M::from_cdr(&full[..len]).is_err(),
            "{} cut at {len} decoded",
            M::TYPE_NAME
        );
    }
    assert!(M::from_cdr(&full).is_ok());
}

#[test]
fn every_truncation_is_an_error() {
    // Each of these ends with a field that reaches the last byte.
    fails_on_every_prefix(&sample_odometry());
    fails_on_every_prefix(&FloatStamped::default());
    fails_on_every_prefix(&Float64MultiArray::vector("thrust", &[1.0; 6]));
    let mut status = DiagnosticStatus::new(Level::Ok, "a", "b", "c");
    status.push("key", 1.5);
    fails_on_every_prefix(&DiagnosticArray {
        header: Header::default(),
        status: vec![status],
    });
}

#[test]
fn unexpected_end_names_the_field() {
    let bytes = FloatStamped::default().to_cdr();
    let err = FloatStamped::from_cdr(&bytes[..bytes.len() - 1]).unwrap_err();
    assert_eq!(
        err,
        DecodeError::UnexpectedEnd {
            field: "data",
            offset: 16,
            needed: 1
        }
    );
    assert!(err.to_string().contains("`data`"));
}

#[test]
fn header_is_checked() {
    assert_eq!(
        FloatStamped::from_cdr(&[0, 1]).unwrap_err(),
        DecodeError::MissingHeader { len: 2 }
    );
    let mut bytes = FloatStamped::default().to_cdr();
    bytes[1] = 0x07; // XCDR2 little-endian
    assert_eq!(
        FloatStamped::from_cdr(&bytes).unwrap_err(),
        DecodeError::UnsupportedEncapsulation {
            found: [0x00, 0x07]
        }
    );
}

#[test]
fn huge_sequence_count_is_refused_before_allocating() {
    let mut bytes = Float64MultiArray::default().to_cdr();
    // layout.dim count is the first u32 of the body.
    bytes[4..8].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(matches!(
        Float64MultiArray::from_cdr(&bytes),
        Err(DecodeError::SequenceTooLong {
            field: "layout.dim",
            count: u32::MAX
        })
    ));
}

#[test]
fn strings_need_their_nul_and_utf8() {
    let mut bytes = Header::new(Time::default(), "ab").to_cdr();
    let last = bytes.len() - 1;
    bytes[last] = b'c';
    assert!(matches!(
        Header::from_cdr(&bytes),
        Err(DecodeError::BadString {
            reason: "no trailing NUL",
            ..
        })
    ));
    let mut bytes = Header::new(Time::default(), "ab").to_cdr();
    bytes[4 + 12] = 0xFF;
    assert!(matches!(
        Header::from_cdr(&bytes),
        Err(DecodeError::BadString {
            reason: "not UTF-8",
            ..
        })
    ));
}

#[test]
fn random_bytes_never_panic() {
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    for n in 0..2000usize {
        let len = n % 800;
        let mut bytes: Vec<u8> = (0..len)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                x as u8
            })
            .collect();
        if len >= 2 {
            bytes[0] = 0;
            bytes[1] = 1;
        }
        let _ = Odometry::from_cdr(&bytes);
        let _ = DiagnosticArray::from_cdr(&bytes);
        let _ = Float64MultiArray::from_cdr(&bytes);
    }
}
