# insn-profile.awk - where a bench call's instructions go: from the same trace as
# insn-count.awk (same -v mark, -v ranges), instructions per function symbol (QEMU prints
# the symbol after the brackets) for call -v call=N (default 2: osf_predict, 16 profiles,
# input 0). Prints "<instructions> <function>", largest first (pipe through sort).
function hex(s,    i, c, v) {
    v = 0; s = tolower(s); sub(/^0x/, "", s)
    for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)); v = v * 16 + c - 1 }
    return v
}
BEGIN {
    nr = 0
    while ((getline line < ranges) > 0) { split(line, a, /\.\./); lo[nr] = hex(a[1]); hi[nr] = hex(a[2]); nr++ }
    m = hex(mark); marks = 0; if (call == "") call = 2
}
/^Trace / {
    s = $0; sub(/^[^[]*\[/, "", s); split(s, f, "/"); pc = hex(f[2])
    if (pc == m) { marks++; next }
    if (marks - 1 != call) next
    for (r = 0; r < nr; r++) if (pc >= lo[r] && pc <= hi[r]) { fn = $NF; if (fn ~ /\]$/) fn = "?"; n[fn]++; break }
}
END { for (fn in n) print n[fn], fn }
