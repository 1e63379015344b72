#!/bin/sh
# Ground-analysis suites (issue 6); appends "passed failed" to build/test-summary like
# tests/run.sh. Usage: ground.sh TEST_BIN SAN_BIN SCRATCH_DIR
set -u
tbin=$1 sbin=$2 scratch=$3
summary=build/test-summary
pass=0 fail=0
mkdir -p "$scratch"
log=$scratch/log
run() {
    name=$1; shift
    if "$@" >"$log" 2>&1; then rc=0; else rc=$?; fi
    line=$(grep -E '^[A-Za-z0-9_.-]+: [0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1)
    if [ -z "$line" ]; then
        cat "$log"; echo "[ground] $name: exit $rc without a summary line"; fail=$((fail + 1)); return
    fi
    p=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\1/')
    f=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\2/')
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi
    [ "$f" -ne 0 ] && cat "$log"
    grep -E '^measured' "$log" || true
    echo "[ground] $line"
    pass=$((pass + p)); fail=$((fail + f))
}
run test_ground_atmos "$tbin/test_ground_atmos"
run test_ground_trace "$tbin/test_ground_trace" "$scratch"
run test_ground_closed "$tbin/test_ground_closed"
run test_ground_mc "$tbin/test_ground_mc"
run test_ground_cli sh tests/test_ground_cli.sh "$sbin" "$scratch/cli"
echo "$pass $fail" >> "$summary"
echo "[ground] suites: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
