#!/bin/sh
# Run the host suites of one numeric kind; append "passed failed" to build/test-summary.
# Usage: run.sh KIND TEST_BIN SAN_BIN GEN
set -u
kind=$1 tbin=$2 sbin=$3 gen=$4
summary=build/test-summary
pass=0 fail=0 log=$(mktemp)
run() {
    name=$1; shift
    if "$@" >"$log" 2>&1; then rc=0; else rc=$?; fi
    line=$(grep -E '^[A-Za-z0-9_.-]+: [0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1)
    if [ -z "$line" ]; then
        cat "$log"; echo "$kind/$name: exit $rc without a summary line"; fail=$((fail + 1)); return
    fi
    p=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\1/')
    f=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\2/')
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi
    [ "$f" -ne 0 ] && cat "$log"
    grep -E '^(measured|worst)' "$log" || true
    echo "[$kind] $line"
    pass=$((pass + p)); fail=$((fail + f))
}
run test_fsw "$tbin/test_fsw"
run test_cos "$tbin/test_cos"
run test_tables "$tbin/test_tables" "$gen"
run test_cli sh tests/test_cli.sh "$sbin" "$gen"
rm -f "$log"
mkdir -p build
echo "$pass $fail" >> "$summary"
echo "[$kind] host suites: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
