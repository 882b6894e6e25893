#!/usr/bin/env bash
# Create the Python environment of the ROS 2 interoperability test: a venv in target/pyenv
# with Eclipse Cyclone DDS from PyPI (its wheel bundles the C library, so no ROS and no
# system package is needed). Idempotent: an existing, working environment is kept.
#
#   scripts/setup-python.sh            # then: EOMPC_REQUIRE_INTEROP=1 cargo test --release --test node_interop
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"
ENV_DIR="target/pyenv"
# The version the peer was written and checked against; override with CYCLONEDDS_VERSION.
CYCLONEDDS_VERSION="${CYCLONEDDS_VERSION:-11.0.1}"

if [ -x "$ENV_DIR/bin/python" ] && "$ENV_DIR/bin/python" -c "import cyclonedds.domain" 2>/dev/null; then
    echo "setup-python: $ENV_DIR already has cyclonedds $("$ENV_DIR/bin/python" -c 'import importlib.metadata as m; print(m.version("cyclonedds"))')"
    exit 0
fi
mkdir -p target
"$PYTHON" -m venv "$ENV_DIR"
"$ENV_DIR/bin/python" -m pip install --quiet --disable-pip-version-check "cyclonedds==$CYCLONEDDS_VERSION"
"$ENV_DIR/bin/python" -c "import cyclonedds.domain, cyclonedds.idl; print('setup-python: cyclonedds', __import__('importlib.metadata').metadata.version('cyclonedds'), 'in $ENV_DIR')"
