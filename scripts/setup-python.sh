#!/usr/bin/env bash
# Create the Python environment of the ROS 2 interoperability tests: a venv in target/pyenv
# with Eclipse Cyclone DDS (its wheel bundles the C library, so no ROS and no system package
# is needed), the MCAP project's reader with its ROS 2 decoder, and `rosbags` (an independent
# pure-Python rosbag2 reader, for the bag-folder test), and what the Python package's tests need
# (numpy, pytest, and maturin to build the wheel in place: `pip install ./python`). Idempotent.
#
#   scripts/setup-python.sh && EOMPC_REQUIRE_INTEROP=1 cargo test --release --test node_interop --test node_mcap --test bag_rosbags
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON="${PYTHON:-python3}"
ENV_DIR="target/pyenv"
# The versions the tests were written and checked against.
PACKAGES=("cyclonedds==${CYCLONEDDS_VERSION:-11.0.1}" "mcap==1.6.0" "mcap-ros2-support==0.6.0"
          "rosbags==0.11.9" "numpy==2.4.6" "pytest==9.2.0" "maturin==1.16.0")
CHECK="import cyclonedds.domain, mcap.reader, mcap_ros2.decoder, rosbags.rosbag2, numpy, pytest, maturin"

if [ -x "$ENV_DIR/bin/python" ] && "$ENV_DIR/bin/python" -c "$CHECK" 2>/dev/null; then
    echo "setup-python: $ENV_DIR is ready"
    exit 0
fi
mkdir -p target
"$PYTHON" -m venv "$ENV_DIR"
"$ENV_DIR/bin/python" -m pip install --quiet --disable-pip-version-check "${PACKAGES[@]}"
"$ENV_DIR/bin/python" -c "$CHECK"
echo "setup-python: installed ${PACKAGES[*]} in $ENV_DIR"
