//! Random argument vectors into the `eompc` binary: subcommands with flags drawn from their
//! own and from the others', values wrong in type, sign, size and finiteness, paths that do
//! not exist or hold garbage. Whatever the vector, eompc exits 0 or 2 (never 101, a panic, or
//! a signal), a refusal is one line naming the problem on standard error, and nothing runs
//! longer than a deadline. Runs are kept short (a forced `--duration`), in a scratch folder.
//! `PROPTEST_CASES` raises the case count (`scripts/fuzz.sh`).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A case that has not ended by then has hung.
const DEADLINE: Duration = Duration::from_secs(60);

const VALUES: &[&str] = &[
    "",
    "0",
    "-1",
    "0.4",
    "1",
    "5",
    "90",
    "1000",
    "1001",
    "1e300",
    "-1e300",
    "1e-300",
    "nan",
    "inf",
    "-inf",
    "abc",
    "1,2",
    "1,2,3",
    "33.75,0,-5",
    "nan,0,0",
    "none",
    "measured",
    "eo-mpc1",
    "co-mpc9",
    "idle",
    "blue-endeavour",
    "lipb",
    "arc-length",
    "solver.tol=1e-6",
    "horizon.control=99",
    "rate_hz=1e-9",
    "solver.tol",
    "=",
    "x=y",
    "2024-05-01T12:00:00Z",
    "-5",
    "18446744073709551616",
    "/nonexistent/file.toml",
    "garbage.toml",
    "garbage.yaml",
    "empty",
    ".",
    "out/new",
];

const FLAGS: &[&str] = &[
    "--controller",
    "--current",
    "--current-direction",
    "--duration",
    "--start",
    "--log-rate",
    "--step",
    "--delay",
    "--set",
    "--trajectory",
    "--waypoints",
    "--scenario",
    "--vehicle",
    "--config",
    "--json",
    "--no-thruster-lag",
    "--no-partial-submersion",
    "--start-time",
    "--mcap",
    "--out",
    "--preset",
    "--radius",
    "--time-law",
    "--site",
    "--rate",
    "--case",
    "--jobs",
    "--controllers",
    "--currents",
    "--progress",
    "--help",
    "--version",
];

/// Each subcommand with what keeps it short and inside the scratch folder.
const SUBCOMMANDS: &[&[&str]] = &[
    &["simulate", "--controller", "idle", "--duration", "0.4"],
    &["simulate", "--controller", "eo-mpc1", "--duration", "0.4"],
    &["simulate", "--duration", "0.4"],
    &[
        "reproduce",
        "--out",
        "repro",
        "--duration",
        "0.4",
        "--controllers",
        "eo-mpc1",
        "--currents",
        "0",
        "--jobs",
        "1",
    ],
    &["trajectory"],
    &["metrics"],
    &["solve"],
    &["analyze"],
    &["no-such-command"],
    &[],
];

fn argv() -> impl Strategy<Value = Vec<String>> {
    let flag = || proptest::sample::select(FLAGS).prop_map(str::to_string);
    let value = || proptest::sample::select(VALUES).prop_map(str::to_string);
    // Mostly a flag with a value, so that values reach their checks.
    let item = prop_oneof![
        4 => (flag(), value()).prop_map(|(f, v)| vec![f, v]),
        1 => flag().prop_map(|f| vec![f]),
        1 => value().prop_map(|v| vec![v]),
        1 => "[ -~]{0,10}".prop_map(|w| vec![w]),
    ];
    (
        proptest::sample::select(SUBCOMMANDS),
        proptest::collection::vec(item, 0..4),
    )
        .prop_map(|(sub, items)| {
            sub.iter()
                .map(|s| s.to_string())
                .chain(items.into_iter().flatten())
                .collect()
        })
}

/// A scratch folder with a garbage file of each kind, an empty file and a folder.
fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eompc-fuzz-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("out")).unwrap();
    std::fs::write(dir.join("garbage.toml"), "a = [1,\n\u{7}\"x").unwrap();
    std::fs::write(dir.join("garbage.yaml"), "waypoints: [[[\n- :").unwrap();
    std::fs::write(dir.join("empty"), "").unwrap();
    dir
}

fn run(dir: &Path, args: &[String]) -> Result<(), TestCaseError> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args(args)
        .current_dir(dir)
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("JOB_COMPLETION_INDEX")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start eompc");
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait for eompc") {
            break status;
        }
        if started.elapsed() > DEADLINE {
            let _ = child.kill();
            let _ = child.wait();
            return Err(TestCaseError::fail(format!(
                "{args:?}: still running after {DEADLINE:?}"
            )));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let mut stderr = String::new();
    std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut stderr).unwrap();
    let code = status.code();
    prop_assert!(
        matches!(code, Some(0) | Some(2)),
        "{args:?}: exit {code:?}\n{stderr}"
    );
    prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    if code == Some(2) {
        // eompc's own refusals are one line; clap's name the argument, then its usage (and a
        // missing subcommand prints the help).
        let first = stderr.lines().next().unwrap_or_default();
        if first.starts_with("eompc: error: ") {
            prop_assert_eq!(
                stderr.trim_end().lines().count(),
                1,
                "{:?}: {}",
                args,
                stderr
            );
        } else {
            prop_assert!(
                first.starts_with("error: ") || stderr.contains("Usage: eompc"),
                "{args:?}: a refusal names the problem, got {stderr:?}"
            );
        }
    }
    Ok(())
}

#[test]
fn any_argument_vector_exits_0_or_2_without_panicking() {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64);
    let config = Config {
        cases,
        rng_seed: RngSeed::Fixed(0x0000_E03C_2026),
        failure_persistence: None,
        max_shrink_iters: 32,
        ..Config::default()
    };
    let dir = scratch();
    let result = TestRunner::new(config).run(&argv(), |args| run(&dir, &args));
    let _ = std::fs::remove_dir_all(&dir);
    result.unwrap();
}
