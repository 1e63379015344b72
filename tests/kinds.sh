#!/bin/sh
# Numeric-kind suites (issue 3) of one kind; appends "passed failed" to build/test-summary
# like tests/run.sh. Usage: kinds.sh KIND TEST_BIN GEN_DIR NOFP_DIR
set -u
kind=$1 tbin=$2 gen=$3 nofp=$4
summary=build/test-summary
pass=0 fail=0
mkdir -p build
log=$(mktemp)
run() {
    name=$1; shift
    if "$@" >"$log" 2>&1; then rc=0; else rc=$?; fi
    line=$(grep -E '^[A-Za-z0-9_.-]+: [0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1)
    if [ -z "$line" ]; then
        cat "$log"; echo "[$kind] $name: exit $rc without a summary line"; fail=$((fail + 1)); return
    fi
    p=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\1/')
    f=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\2/')
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi
    [ "$f" -ne 0 ] && cat "$log"
    grep -E '^(measured|worst)' "$log" || true
    echo "[$kind] $line"
    pass=$((pass + p)); fail=$((fail + f))
}
run test_kinds_decode "$tbin/test_kinds_decode" "$gen"
run test_kinds_sweep "$tbin/test_kinds_sweep" "$gen"
if [ "$kind" = fixed ]; then
    run test_kinds_range "$tbin/test_kinds_range"
    run test_kinds_golden "$tbin/test_kinds_golden"
    run test_kinds_nofp sh tests/test_kinds_nofp.sh "$nofp"
fi
rm -f "$log"
echo "$pass $fail" >> "$summary"
echo "[$kind] kinds suites: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
