#!/bin/sh
# Run the host suites of one numeric kind; append "passed failed" to build/test-summary.
# Usage: run.sh KIND TEST_BIN SAN_BIN GEN
set -u
kind=$1 tbin=$2 sbin=$3 gen=$4
pass=0 fail=0 log=$(mktemp)
. tests/suite.sh
run test_fsw "$tbin/test_fsw"
run test_cos "$tbin/test_cos"
run test_tables "$tbin/test_tables" "$gen"
run test_cli sh tests/test_cli.sh "$sbin" "$gen"
rm -f "$log"
append_summary
echo "[$kind] host suites: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
