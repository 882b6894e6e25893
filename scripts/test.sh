#!/usr/bin/env bash
# The whole test suite, with its set-up: the Python environment of the ROS 2 interoperability
# tests (Cyclone DDS from PyPI, into target/pyenv), then every Rust test in release mode, then
# the Python package's (its wheel built on the same release artifacts, scripts/test-python.sh).
# The interop tests are required here (they fail instead of skipping if Python is missing);
# under plain `cargo test` they are listed as ignored, with the reason.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-python.sh
EOMPC_REQUIRE_INTEROP=1 cargo test --workspace --release --features eompc/interop "$@"
scripts/test-python.sh
