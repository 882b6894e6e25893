//! `--mcap` and `--start-time` on the command line: `reproduce --mcap` gives every run a bag
//! on one clock, and bad bag paths or start times exit 2 naming what is wrong.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn eompc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eompc"))
        .args(args)
        .output()
        .expect("run eompc")
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("eompc-cli-bag-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// The `starting_time` of a bag's metadata.yaml [ns].
fn starting_time(bag: &Path) -> u64 {
    let yaml = std::fs::read_to_string(bag.join("metadata.yaml")).expect("metadata.yaml");
    let line = yaml
        .lines()
        .find(|l| l.trim_start().starts_with("nanoseconds_since_epoch:"))
        .expect("a starting time");
    line.split(':').nth(1).unwrap().trim().parse().unwrap()
}

#[test]
fn reproduce_writes_a_bag_per_run_on_one_clock() {
    let dir = temp_dir("reproduce");
    let out = eompc(&[
        "reproduce",
        "--controllers",
        "co-mpc1,eo-mpc1",
        "--currents",
        "0",
        "--duration",
        "0.6",
        "--jobs",
        "1",
        "--mcap",
        "--start-time",
        "2024-05-01T12:00:00Z",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let bags: Vec<PathBuf> = std::fs::read_dir(dir.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().path().join("bag"))
        .collect();
    // the two study runs and EO-PF's of "Beyond the study"
    assert_eq!(bags.len(), 3, "{bags:?}");
    assert!(dir.join("runs/eo-pf-current-0.0/bag").is_dir());
    for bag in &bags {
        assert!(bag.join("bag_0.mcap").is_file(), "{}", bag.display());
        assert_eq!(starting_time(bag), 1_714_564_800_000_000_000);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_bag_paths_and_start_times_exit_2() {
    let dir = temp_dir("errors");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("old.mcap");
    std::fs::write(&file, b"an old recording").unwrap();
    let idle = ["simulate", "--controller", "idle", "--duration", "0.5"];
    let run = |extra: &[&str]| {
        let out = eompc(&[&idle[..], extra].concat());
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        err.lines().next().unwrap_or_default().to_string()
    };
    let err = run(&["--mcap", file.to_str().unwrap()]);
    assert!(
        err.contains("--mcap") && err.contains("old.mcap") && err.contains("not a folder"),
        "{err}"
    );
    assert_eq!(std::fs::read(&file).unwrap(), b"an old recording");
    let err = run(&["--start-time", "noon"]);
    assert!(
        err.contains("--start-time") && err.contains("RFC 3339"),
        "{err}"
    );
    let err = run(&["--start-time", "2100-01-01T00:00:00Z"]);
    assert!(err.contains("2038"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
