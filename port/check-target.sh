#!/bin/sh
# check-target.sh KEY DIR BUDGETS LOG... - one target's verdict for make test: the suite
# logs (already passed, see run-suite.sh) counted, the module-alone link (alone-link.sh) and
# the budgets (check-budgets.awk). Appends "passed failed" to build/test-summary.
set -u
. port/counts.sh
key=$1 dir=$2 budgets=$3
shift 3
pass=0 fail=0
for log in "$@"; do
    add_counts "$log"
done
if [ -f "$dir/alone.txt" ]; then # written by alone-link.sh only when it passed
    pass=$((pass + 1))
fi
awk -v k="$key." '
    { sub(k, "", $1); v[$1] = $2 }
    END {
        s = "[" substr(k, 1, length(k) - 1) "] measured:"
        if ("insns_per_profile" in v) s = s " " v["insns_per_profile"] " insns/profile, " v["insns_per_call_16"] " insns/call (16 profiles),"
        print s " stack predict " v["stack_bytes_predict"] " B, load " v["stack_bytes_load"] " B, code " v["code_bytes"] " B"
    }' "$dir/bench.txt"
out=$(awk -v key="$key" -f port/check-budgets.awk "$budgets" "$dir/bench.txt")
echo "$out" | grep -v '^checks ' | sed "s/^/[$key]/"
bp=$(echo "$out" | awk '$1 == "checks" { print $2 }')
bf=$(echo "$out" | awk '$1 == "checks" { print $3 }')
bo=$(echo "$out" | awk '$1 == "checks" { print $4 }')
pass=$((pass + ${bp:-0})); fail=$((fail + ${bf:-1}))
append_summary
[ "${bo:-0}" -gt 0 ] && pend=", $bo pending over budget (see above)" || pend=""
echo "[$key] target checks: $pass passed, $fail failed$pend"
[ "$fail" -eq 0 ]
