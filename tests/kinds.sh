#!/bin/sh
# Numeric-kind suites (issue 3) of one kind; appends "passed failed" to build/test-summary
# like tests/run.sh. Usage: kinds.sh KIND TEST_BIN GEN_DIR NOFP_DIR
set -u
kind=$1 tbin=$2 gen=$3 nofp=$4
pass=0 fail=0
mkdir -p build
log=$(mktemp)
. tests/suite.sh
run test_kinds_decode "$tbin/test_kinds_decode" "$gen"
run test_kinds_sweep "$tbin/test_kinds_sweep" "$gen"
if [ "$kind" = fixed ]; then
    run test_kinds_range "$tbin/test_kinds_range"
    run test_kinds_golden "$tbin/test_kinds_golden"
    run test_kinds_nofp sh tests/test_kinds_nofp.sh "$nofp"
fi
rm -f "$log"
append_summary
echo "[$kind] kinds suites: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
