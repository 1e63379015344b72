# check-budgets.awk - hold one target's measured figures (bench.txt) to port/budgets.txt.
# Usage: awk -v key=<target>.<kind> -f check-budgets.awk budgets.txt bench.txt
# A budget line is "<target> <kind> <metric> <op> <bound>" (globs allowed in target and kind;
# op is <=, >= or ==; bound a number or another metric of the same target and kind).
# A line that applies to key needs its metric present and numeric. A line may end in
# "pending <why>": a budget the module does not meet yet, in code another change owns;
# it is measured and printed as OVER (or ok), and does not fail. Prints one line per check
# and, last, "checks <passed> <failed> <pending over budget>".
function num(v) { return v ~ /^-?[0-9]+(\.[0-9]+)?$/ }
function glob(p, s) { gsub(/\./, "\\.", p); gsub(/\*/, ".*", p); return s ~ ("^" p "$") }
FNR == NR {
    if ($0 ~ /^[ \t]*(#|$)/) next
    n++; bt[n] = $1; bk[n] = $2; bm[n] = $3; bop[n] = $4; bb[n] = $5; pend[n] = ""
    if ($6 == "pending") { pend[n] = $0; sub(/^.*[ \t]pending[ \t]*/, "", pend[n]); if (pend[n] == "") pend[n] = "?" }
    next
}
{ val[$1] = $2 }
END {
    split(key, tk, "."); pass = fail = over = 0
    for (i = 1; i <= n; i++) {
        if (!glob(bt[i], tk[1]) || !glob(bk[i], tk[2])) continue
        m = key "." bm[i]; v = val[m]
        bound = num(bb[i]) ? bb[i] : val[key "." bb[i]]
        what = m " = " (v == "" ? "(missing)" : v) " " bop[i] " " bb[i] (num(bb[i]) ? "" : " (" bound ")")
        ok = num(v) && num(bound)
        if (ok && bop[i] == "<=") ok = v + 0 <= bound + 0
        else if (ok && bop[i] == ">=") ok = v + 0 >= bound + 0
        else if (ok && bop[i] == "==") ok = v + 0 == bound + 0
        else if (ok) ok = 0
        if (ok) { pass++; print "  ok   " what (pend[i] != "" ? " (was pending: " pend[i] ")" : "") }
        else if (pend[i] != "") { over++; print "  OVER " what " -- pending: " pend[i] }
        else { fail++; print "  FAIL " what }
    }
    print "checks " pass " " fail " " over
}
