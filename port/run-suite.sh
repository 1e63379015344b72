#!/bin/sh
# run-suite.sh LOG KEY CMD... - run one suite binary (under its emulator), keep its output
# in LOG, and pass only when it exits 0 and ends with "<name>: N passed, 0 failed".
# The log is written under a temporary name and renamed only on success, so make reruns
# a failure.
set -u
. port/counts.sh
log=$1 key=$2
tmp=$log.$$.tmp # unique: other make runs may share the tree
shift 2
if timeout "${PORT_TIMEOUT:-300}" "$@" >"$tmp" 2>&1; then rc=0; else rc=$?; fi
line=$(summary_line "$tmp")
case "$rc:$line" in
0:*": "*" passed, 0 failed")
    echo "[$key] $line"
    mv "$tmp" "$log"
    ;;
*)
    cat "$tmp"
    [ "$rc" -eq 124 ] && echo "[$key] timed out after ${PORT_TIMEOUT:-300} s: $*"
    echo "[$key] FAILED (exit $rc): $*"
    exit 1
    ;;
esac
