//! The bag's clock: the run's simulated time t offset by a start time, so that bags of several
//! runs played together line up (or, with the wall clock, sort by when they were made).
//! A start time is given as nanoseconds since the Unix epoch or as an RFC 3339 date-time.

/// The latest start time: header stamps hold whole seconds in an `int32` (2038-01-19).
pub const MAX_START_NS: u64 = (i32::MAX as u64 - 86_400) * 1_000_000_000;

/// The wall clock now [ns since the epoch].
pub fn wall_clock_ns() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| u64::try_from(d.as_nanos()).unwrap_or(u64::MAX))
}

/// A start time from `text`: an integer of nanoseconds since the Unix epoch
/// (`1700000000000000000`), or an RFC 3339 date-time (`2024-05-01T12:00:00Z`,
/// `2024-05-01T14:00:00.5+02:00`). Times before the epoch or after [`MAX_START_NS`] are refused.
pub fn parse_start_time(text: &str) -> Result<u64, String> {
    let text = text.trim();
    let ns = if !text.is_empty() && text.bytes().all(|b| b.is_ascii_digit()) {
        text.parse::<u64>()
            .map_err(|_| format!("{text:?}: too many nanoseconds"))?
    } else {
        rfc3339_ns(text).map_err(|why| {
            format!(
                "{text:?}: {why} (expected nanoseconds since the Unix epoch or an RFC 3339 \
                 date-time such as 2024-05-01T12:00:00Z)"
            )
        })?
    };
    if ns > MAX_START_NS {
        return Err(format!(
            "{text:?}: after 2038-01-18, which ROS 2 header stamps (int32 seconds) cannot hold"
        ));
    }
    Ok(ns)
}

/// Days from 1970-01-01 to the civil date (proleptic Gregorian; Howard Hinnant's algorithm).
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let doy = (153 * (m + if m > 2 { -3 } else { 9 }) + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

fn days_in_month(y: i64, m: i64) -> i64 {
    match m {
        2 if (y % 4 == 0 && y % 100 != 0) || y % 400 == 0 => 29,
        2 => 28,
        4 | 6 | 9 | 11 => 30,
        _ => 31,
    }
}

/// `YYYY-MM-DD[T ]HH:MM:SS[.fraction](Z|±HH:MM)` → ns since the epoch.
fn rfc3339_ns(s: &str) -> Result<u64, &'static str> {
    let b = s.as_bytes();
    let num = |from: usize, len: usize| -> Result<i64, &'static str> {
        let part = b.get(from..from + len).ok_or("too short")?;
        if !part.iter().all(u8::is_ascii_digit) {
            return Err("a date or time field is not a number");
        }
        Ok(part.iter().fold(0, |n, d| n * 10 + i64::from(d - b'0')))
    };
    let sep = |at: usize, allowed: &[u8]| -> Result<(), &'static str> {
        match b.get(at) {
            Some(c) if allowed.contains(&c.to_ascii_uppercase()) => Ok(()),
            _ => Err("not of the form YYYY-MM-DDTHH:MM:SSZ"),
        }
    };
    let (y, mo, d) = (num(0, 4)?, num(5, 2)?, num(8, 2)?);
    sep(4, b"-")?;
    sep(7, b"-")?;
    sep(10, b"T ")?;
    let (h, mi, sec) = (num(11, 2)?, num(14, 2)?, num(17, 2)?);
    sep(13, b":")?;
    sep(16, b":")?;
    if !(1..=12).contains(&mo) || d < 1 || d > days_in_month(y, mo) {
        return Err("no such date");
    }
    if h > 23 || mi > 59 || sec > 60 {
        return Err("no such time of day");
    }
    let mut at = 19;
    let mut fraction_ns = 0i64;
    if b.get(at) == Some(&b'.') {
        at += 1;
        let digits = b[at..].iter().take_while(|c| c.is_ascii_digit()).count();
        if digits == 0 {
            return Err("a decimal point without digits");
        }
        for (i, c) in b[at..at + digits].iter().enumerate().take(9) {
            fraction_ns += i64::from(c - b'0') * 10i64.pow(8 - i as u32);
        }
        at += digits;
    }
    let offset_s = match b.get(at).map(u8::to_ascii_uppercase) {
        Some(b'Z') if at + 1 == b.len() => 0,
        Some(sign @ (b'+' | b'-')) if at + 6 == b.len() => {
            sep(at + 3, b":")?;
            let (oh, om) = (num(at + 1, 2)?, num(at + 4, 2)?);
            if oh > 23 || om > 59 {
                return Err("no such UTC offset");
            }
            let o = oh * 3600 + om * 60;
            if sign == b'+' {
                o
            } else {
                -o
            }
        }
        _ => return Err("no time zone (Z or ±HH:MM) at the end"),
    };
    // A leap second (:60) is counted as the first second of the next minute, as POSIX does.
    let seconds = days_from_civil(y, mo, d) * 86_400 + h * 3600 + mi * 60 + sec - offset_s;
    if seconds < 0 {
        return Err("before the Unix epoch");
    }
    Ok((seconds as u64)
        .saturating_mul(1_000_000_000)
        .saturating_add(fraction_ns as u64))
}
