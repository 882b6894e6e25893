//! The bag's start time from the command line: nanoseconds or RFC 3339, checked against
//! epoch seconds computed independently (GNU `date -u -d … +%s`), and refused with a reason.

use sim::record::clock::{parse_start_time, MAX_START_NS};

const S: u64 = 1_000_000_000;

#[test]
fn rfc3339_gives_the_epoch_nanoseconds() {
    assert_eq!(parse_start_time("1970-01-01T00:00:00Z"), Ok(0));
    assert_eq!(
        parse_start_time("2024-05-01T12:00:00Z"),
        Ok(1_714_564_800 * S)
    );
    assert_eq!(
        parse_start_time("2024-05-01t12:00:00z"),
        Ok(1_714_564_800 * S)
    );
    assert_eq!(
        parse_start_time("2024-05-01 12:00:00Z"),
        Ok(1_714_564_800 * S)
    );
    assert_eq!(
        parse_start_time("2024-05-01T14:00:00.5+02:00"),
        Ok(1_714_564_800 * S + S / 2)
    );
    assert_eq!(
        parse_start_time("2024-05-01T11:30:00.123456789-00:30"),
        Ok(1_714_564_800 * S + 123_456_789)
    );
    // A leap day, and digits past the nanosecond ignored.
    assert_eq!(
        parse_start_time("2000-02-29T23:59:59.0000000019Z"),
        Ok(951_868_799 * S + 1)
    );
}

#[test]
fn integers_are_nanoseconds() {
    assert_eq!(parse_start_time("0"), Ok(0));
    assert_eq!(
        parse_start_time("1700000000123456789"),
        Ok(1_700_000_000_123_456_789)
    );
    assert_eq!(
        parse_start_time(&MAX_START_NS.to_string()),
        Ok(MAX_START_NS)
    );
}

#[test]
fn bad_times_say_why() {
    let why = |s: &str| parse_start_time(s).unwrap_err();
    assert!(why("yesterday").contains("RFC 3339"));
    assert!(why("2024-05-01T12:00:00").contains("no time zone"));
    assert!(why("2001-02-29T00:00:00Z").contains("no such date"));
    assert!(why("2024-13-01T00:00:00Z").contains("no such date"));
    assert!(why("2024-05-01T24:00:00Z").contains("no such time"));
    assert!(why("2024-05-01T12:00:00.Z").contains("decimal point"));
    assert!(why("1969-12-31T23:59:59Z").contains("before the Unix epoch"));
    assert!(why("2040-01-01T00:00:00Z").contains("2038"));
    assert!(why("9999-12-31T23:59:59Z").contains("2038"));
    assert!(why(&(MAX_START_NS + 1).to_string()).contains("2038"));
    assert!(why("99999999999999999999999").contains("too many"));
    assert!(why("-5").contains("RFC 3339"));
    assert!(why("").contains("RFC 3339"));
}
