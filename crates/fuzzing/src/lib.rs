//! What the property tests of `tests/` share: a deterministic configuration whose case count
//! `PROPTEST_CASES` raises (`scripts/fuzz.sh`), and strategies that mutate valid input — text
//! line by line and token by token, bytes by flips, cuts and splices — so that most cases get
//! past the first parser and reach the checks behind it.
#![deny(missing_docs)]

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

/// The seed of every property: a failure repeats on every machine.
pub const SEED: u64 = 0x0000_E03C_2026;

/// `default_cases` cases (or `PROPTEST_CASES`), from [`SEED`], no regression files, and
/// shrinking bounded so a failure is reported in seconds.
pub fn config(default_cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default_cases);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(SEED),
        failure_persistence: None,
        max_shrink_iters: 256,
        ..Config::default()
    }
}

/// Values that break loaders: wrong types, non-finite and absurd numbers, empty things.
pub const NASTY_VALUES: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "1e300",
    "-1e300",
    "0",
    "-0.0",
    "-1",
    "1e-300",
    "4294967296",
    "18446744073709551616",
    "-9223372036854775809",
    "\"\"",
    "\"x\"",
    "true",
    "[]",
    "[1, 2]",
    "{}",
    "{ a = 1 }",
    "1979-05-27T07:32:00Z",
    "0.1",
    "1000",
    "1001",
    "100000",
];

/// One edit of a text.
#[derive(Debug, Clone)]
pub enum TextEdit {
    /// Drop line i (mod the line count).
    DeleteLine(usize),
    /// Repeat line i.
    DuplicateLine(usize),
    /// Swap lines i and j.
    SwapLines(usize, usize),
    /// Replace what follows `=` or `:` on line i by a nasty value.
    ReplaceValue(usize, &'static str),
    /// Insert a string at a character position.
    Insert(usize, String),
    /// Cut the text at a character position.
    Truncate(usize),
}

fn edit_strategy() -> impl Strategy<Value = TextEdit> {
    prop_oneof![
        1 => any::<usize>().prop_map(TextEdit::DeleteLine),
        1 => any::<usize>().prop_map(TextEdit::DuplicateLine),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(i, j)| TextEdit::SwapLines(i, j)),
        4 => (any::<usize>(), proptest::sample::select(NASTY_VALUES))
            .prop_map(|(i, v)| TextEdit::ReplaceValue(i, v)),
        1 => (any::<usize>(), "[ -~\n\u{80}-\u{10ffff}]{0,8}").prop_map(|(i, s)| TextEdit::Insert(i, s)),
        1 => any::<usize>().prop_map(TextEdit::Truncate),
    ]
}

/// `text` with `edit` applied.
pub fn apply(text: &str, edit: &TextEdit) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len().max(1);
    let at_char = |i: usize| {
        let chars = text.chars().count() + 1;
        text.char_indices()
            .nth(i % chars)
            .map_or(text.len(), |(b, _)| b)
    };
    match edit {
        TextEdit::DeleteLine(i) if !lines.is_empty() => {
            lines.remove(i % n);
        }
        TextEdit::DuplicateLine(i) if !lines.is_empty() => {
            let line = lines[i % n].clone();
            lines.insert(i % n, line);
        }
        TextEdit::SwapLines(i, j) if !lines.is_empty() => lines.swap(i % n, j % n),
        TextEdit::ReplaceValue(i, value) if !lines.is_empty() => {
            let line = &mut lines[i % n];
            if let Some(at) = line.find(['=', ':']) {
                line.truncate(at + 1);
                line.push(' ');
                line.push_str(value);
            }
        }
        TextEdit::Insert(i, s) => {
            let at = at_char(*i);
            return format!("{}{s}{}", &text[..at], &text[at..]);
        }
        TextEdit::Truncate(i) => return text[..at_char(*i)].to_string(),
        _ => {}
    }
    let mut out = lines.join("\n");
    out.push('\n');
    out
}

/// `base` with 1 to `max_edits` edits applied.
pub fn mutated_text(base: &'static str, max_edits: usize) -> impl Strategy<Value = String> {
    proptest::collection::vec(edit_strategy(), 1..=max_edits)
        .prop_map(move |edits| edits.iter().fold(base.to_string(), |t, e| apply(&t, e)))
}

/// `base` with a few bytes flipped, a cut, or a splice of random bytes.
pub fn mutated_bytes(base: Vec<u8>) -> impl Strategy<Value = Vec<u8>> {
    let len = base.len();
    prop_oneof![
        proptest::collection::vec((any::<usize>(), any::<u8>()), 1..4).prop_map({
            let base = base.clone();
            move |flips| {
                let mut b = base.clone();
                for (i, v) in flips {
                    if !b.is_empty() {
                        let n = b.len();
                        b[i % n] ^= v | 1;
                    }
                }
                b
            }
        }),
        (0..=len).prop_map({
            let base = base.clone();
            move |cut| base[..cut].to_vec()
        }),
        (0..=len, proptest::collection::vec(any::<u8>(), 0..16)).prop_map(move |(at, bytes)| {
            let mut b = base.clone();
            b.splice(at..at, bytes);
            b
        }),
    ]
}

/// Whether an error message points somewhere a user can look: a line, one of `fields` (the
/// dotted keys a document has), a quoted key, or the file as a whole.
pub fn names_a_place(message: &str, fields: &[&str]) -> bool {
    message.contains("line ")
        || message.contains("the file as a whole")
        || message.contains('`')
        || fields.iter().any(|f| message.contains(f))
}
