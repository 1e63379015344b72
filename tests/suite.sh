# shellcheck shell=sh
# suite.sh - sourced by tests/run.sh and tests/kinds.sh: run one suite, fold its
# "<name>: N passed, M failed" line into $pass/$fail (a non-zero exit with no failure
# counted, or no summary line at all, counts as one failure). Needs $kind and $log.
. port/counts.sh
run() {
    name=$1; shift
    if "$@" >"$log" 2>&1; then rc=0; else rc=$?; fi
    line=$(summary_line "$log")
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
