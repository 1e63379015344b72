# shellcheck shell=sh
# counts.sh - sourced by the port scripts: the test-summary conventions (TEAM.md).
# summary_line LOG: the last "<name>: N passed, M failed" line of a suite's output.
summary_line() {
    grep -E '^[A-Za-z0-9_.-]+: [0-9]+ passed, [0-9]+ failed$' "$1" | tail -n 1
}
# add_counts LOG: add the log's counts to $pass and $fail (no summary line: one failure).
add_counts() {
    _line=$(summary_line "$1")
    _p=$(echo "$_line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\1/')
    _f=$(echo "$_line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\2/')
    pass=$((pass + ${_p:-0})); fail=$((fail + ${_f:-1}))
}
# append_summary: record $pass and $fail in build/test-summary (summed by make test).
append_summary() {
    mkdir -p build
    echo "$pass $fail" >> build/test-summary
}
