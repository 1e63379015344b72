#!/bin/sh
# check-bench-host.sh OUT - a short osf-bench run (OUT) has every metric as a number, the
# module and the naive code agree (same predictions), and the module is faster.
# Appends "passed failed" to build/test-summary.
set -u
. port/counts.sh
out=$1
res=$(awk '
    { v[$1] = $2 }
    function chk(ok, what) { if (ok) { p++ } else { f++; print "  FAIL " what } }
    END {
        n = split("ns_per_call_16 ns_per_call_8 ns_per_profile naive_ns_per_call_16 naive_ratio naive_max_rel_diff", m, " ")
        for (i = 1; i <= n; i++) { k = "host.double." m[i]; chk(v[k] ~ /^[0-9.e+-]+$/, k " missing or not a number") }
        chk(v["host.double.naive_max_rel_diff"] + 0 < 1e-8, "osf and naive disagree: " v["host.double.naive_max_rel_diff"])
        chk(v["host.double.naive_ratio"] + 0 > 1, "osf not faster than the naive code: ratio " v["host.double.naive_ratio"])
        print "checks " p + 0 " " f + 0
    }' "$out")
echo "$res" | grep -v '^checks '
p=$(echo "$res" | awk '$1 == "checks" { print $2 }')
f=$(echo "$res" | awk '$1 == "checks" { print $3 }')
echo "[host.double] osf-bench: $(grep -E 'ns_per_call_16|naive_ratio' "$out" | tr '\n' ' ')"
echo "[host.double] bench checks: $p passed, $f failed"
pass=$p fail=$f
append_summary
[ "$f" -eq 0 ]
