#!/bin/sh
# run-bench.sh OUT "EXTRA" CMD... - run the bench binary (tests/target/bench_target.c) once,
# EXTRA (emulator options, may be empty) appended after CMD; keep its output in OUT.
set -u
out=$1 extra=$2
tmp=$out.$$.tmp # unique: other make runs may share the tree
shift 2
# shellcheck disable=SC2086 # EXTRA is a list of options
if timeout "${PORT_TIMEOUT:-300}" "$@" $extra >"$tmp" 2>&1 && grep -q '^bench_target: ok$' "$tmp"; then
    mv "$tmp" "$out"
else
    cat "$tmp"
    echo "bench run failed: $* $extra"
    exit 1
fi
