//! The Python environment of the interop tests (`scripts/setup-python.sh` → target/pyenv).
//! Shared by the `node_*` tests through `#[path]`.

use std::path::PathBuf;
use std::process::{Command, Stdio};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The venv's Python if it can import every module in `modules`; otherwise `None` after a
/// loud SKIPPED message, or a panic when `EOMPC_REQUIRE_INTEROP` is set (CI sets it).
pub fn python_with(test: &str, modules: &[&str]) -> Option<PathBuf> {
    let py = root().join("target/pyenv/bin/python");
    let imports = modules
        .iter()
        .map(|m| format!("import {m}"))
        .collect::<Vec<_>>()
        .join("; ");
    let ok = Command::new(&py)
        .args(["-c", &imports])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if ok {
        return Some(py);
    }
    let msg = format!(
        "{test}: SKIPPED — target/pyenv has no Python with {}; run scripts/setup-python.sh \
         (CI sets EOMPC_REQUIRE_INTEROP=1 so this cannot skip there)",
        modules.join(", ")
    );
    let required = std::env::var("EOMPC_REQUIRE_INTEROP").is_ok_and(|v| !v.is_empty() && v != "0");
    if required {
        panic!("{msg}");
    }
    eprintln!("\n*** {msg} ***\n");
    None
}
