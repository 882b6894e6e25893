#!/usr/bin/env bash
# The Python package's tests: build the wheel from python/ and install it into target/pyenv
# (maturin from the pinned set-up; python/ is a workspace member, so after
# `cargo test --workspace --release` only pyo3, numpy and the binding compile), then run
# python/tests with pytest, which compares the binding with target/release/eompc.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-python.sh
export PATH="$PWD/target/pyenv/bin:$PATH"
[ -x target/release/eompc ] || cargo build --release --bin eompc
started=$(date +%s)
pip install --quiet --disable-pip-version-check --no-build-isolation --force-reinstall --no-deps ./python
echo "test-python: the wheel built and installed in $(( $(date +%s) - started )) s"
python -m pytest python/tests -q "$@"
