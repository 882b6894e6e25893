#!/usr/bin/env bash
# The property tests with many more cases than CI runs: every rosmsg decoder, the file loaders
# (vehicle, controller and its --set overrides, scenario, site, campaign, scenario set,
# waypoints), Controller::step, and the command line (crates/fuzzing, tests/fuzz_cli.rs).
# Deterministic: the same N gives the same cases. Prints each property's case count and time.
#
#   scripts/fuzz.sh [N]     N cases per property [default 10000]; the CLI property gets N/20
#                           (each case starts the binary) and Controller::step N/10 (a solve
#                           each), unless CLI_CASES / STEP_CASES say otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
N="${1:-10000}"
CLI_CASES="${CLI_CASES:-$((N / 20 > 0 ? N / 20 : 1))}"
STEP_CASES="${STEP_CASES:-$((N / 10 > 0 ? N / 10 : 1))}"
LOCK=(flock /tmp/eompc-build.lock)
command -v flock >/dev/null || LOCK=()

"${LOCK[@]}" cargo build --release --tests -p fuzzing -p eompc >target/fuzz-build.log 2>&1 ||
    { cat target/fuzz-build.log; exit 1; }

run() { # name cases cargo-test-args...
    local name="$1" cases="$2"
    shift 2
    local start ms
    start=$(date +%s%N)
    if PROPTEST_CASES="$cases" "${LOCK[@]}" cargo test --release -q "$@" >"target/fuzz-$name.log" 2>&1; then
        ms=$((($(date +%s%N) - start) / 1000000))
        printf '%-18s %9s cases  %5d.%01d s  ok\n' "$name" "$cases" $((ms / 1000)) $((ms % 1000 / 100))
    else
        printf '%-18s %9s cases  FAILED (target/fuzz-%s.log)\n' "$name" "$cases" "$name"
        FAILED=1
    fi
}

FAILED=0
run rosmsg-decoders "$N" -p fuzzing --test rosmsg_decoders
run config-files "$N" -p fuzzing --test config_files
run controller-step "$STEP_CASES" -p fuzzing --test controller_step
run cli "$CLI_CASES" --test fuzz_cli
exit "$FAILED"
