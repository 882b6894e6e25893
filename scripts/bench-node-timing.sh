#!/usr/bin/env bash
# Loop jitter and end-to-end latency of `eompc node` over ROS 2, closed loop with
# `eompc sim-node` (pose_gt at 100 Hz) on one machine: a 60 s run at 5 Hz and one at 50 Hz.
# Above 5 Hz the controller runs on the non-uniform grid (first interval the period, then
# 0.2 s) with enough stages for the study's 3 s horizon (16 at 50 Hz: 3.02 s).
# Prints each run's summary (jitter = woke - deadline; latency = command published - receive
# time of the state it was computed from, first use of each state; compute = woke -> published).
#
#   cargo build --release && scripts/bench-node-timing.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/eompc
SECONDS_RUN="${1:-60}"
DOMAIN="${BENCH_DOMAIN:-$((150 + $$ % 50))}"
for RATE in ${RATES:-5 50}; do
    GRID=()
    if [ "$RATE" -gt 5 ]; then
        STAGES=$(python3 -c "import math; print(1 + math.ceil((3 - 1 / $RATE) / 0.2 - 1e-9))")
        GRID=(--set horizon.stage_s=0.2 --set "horizon.prediction=$STAGES")
    fi
    "$BIN" sim-node --domain-id "$DOMAIN" --rate 100 --duration "$((SECONDS_RUN + 3))" --start 33.75,0,-1 --json \
        > "target/bench-sim-$RATE.json" 2>/dev/null &
    SIM=$!
    sleep 0.5
    "$BIN" node --domain-id "$DOMAIN" --rate "$RATE" "${GRID[@]}" --duration "$SECONDS_RUN" --json \
        > "target/bench-node-$RATE.json" 2>/dev/null
    wait "$SIM"
    python3 - "$RATE" "target/bench-node-$RATE.json" <<'PY'
import json, sys
rate, path = sys.argv[1], sys.argv[2]
s = json.load(open(path))
def fmt(p): return f"p50 {p['p50_us']:.0f} us, p99 {p['p99_us']:.0f} us, max {p['max_us']:.0f} us (n={p['count']})"
print(f"{rate} Hz, {s['duration_s']:.1f} s, {s['cycles']} cycles, {s['missed_deadlines']} missed deadlines, "
      f"{s['zero_thrust_cycles']} zero-thrust cycles")
print(f"  jitter  {fmt(s['jitter'])}")
print(f"  latency {fmt(s['latency'])}")
print(f"  compute {fmt(s['compute'])}")
PY
done
