# SPDX-License-Identifier: Apache-2.0
# bench-metrics.awk - one "<target>.<kind>.<metric> <value>" line per figure (-v k=target.kind)
# from the static figures (static.txt, already in that form), the alone link (alone.txt),
# the bench run's output (bench.out) and the trace counts (bench.counts; call order in
# tests/target/bench_target.c; the cycle estimates of cycles.awk on Cortex-M).
# Per-profile figures are the slope between the 16- and the 8-profile table, rounded up:
# the worst input's for predict (and its cycles); the per-call part is what a 16-profile
# call costs beyond 16 profiles. The calls on the 32-profile table (OSF_MAX_PROFILES of the
# default build, after the verify calls) give the longest call: its worst input's count
# and, on Cortex-M, cycles.
function ceil(x) { return x == int(x) ? x : int(x) + 1 }
FILENAME ~ /static\.txt$/ { print; next }
# alone.txt (alone-link.sh): "alone", or "int-helpers <names>" still taken from libgcc
FILENAME ~ /alone\.txt$/ { print k ".libgcc_helpers " ($1 == "alone" ? 0 : NF - 1); next }
$1 == "calls" { ncalls = $2; ninputs = $4; p16 = $6; p8 = $7; p32 = $8 }
$1 == "cycles" { cyc[$2] = $3; wsc[$2] = $4 + $5; havecyc = 1 }
$1 == "stack_load" { print k ".stack_bytes_load_measured " $2 }
$1 == "stack_predict" { print k ".stack_bytes_predict_measured " $2 }
$1 == "hook" && $2 ~ /^[0-9]+$/ { hook[$2] = $3; havehook = 1 }
$1 == "call" { cnt[$2] = $3; havecnt = 1 }
# hook x tick - trace over predict calls first, first+2, ... (-v tick: instructions per
# counter tick under -icount shift=0: 1 for mcycle, 40 for the MPS2 SysTick at 25 MHz)
function crosscheck(first, name,    i, off, lo, hi) {
    lo = hi = hook[first] * tick - cnt[first]
    for (i = first; i < ncalls; i += 2) { off = hook[i] * tick - cnt[i]; if (off < lo) lo = off; if (off > hi) hi = off }
    print k "." name "_min " lo; print k "." name "_max " hi; print k "." name "_spread " hi - lo
}
END {
    if (!havecnt) exit 0
    if (ncalls == "" || !((ncalls - 1) in cnt)) { print "bench-metrics.awk: " k ": trace counts incomplete" > "/dev/stderr"; exit 1 }
    w16 = w8 = slope = 0; m16 = -1
    for (i = 0; i < ninputs; i++) {
        a = cnt[2 + 2 * i]; b = cnt[3 + 2 * i]
        if (a > w16) w16 = a
        if (m16 < 0 || a < m16) m16 = a
        if (b > w8) w8 = b
        s = (a - b) / (p16 - p8); if (s > slope) slope = s
    }
    print k ".insns_per_call_" p16 " " w16
    print k ".insns_per_call_" p16 "_best " m16
    print k ".insns_per_call_" p8 " " w8
    slope = ceil(slope)
    print k ".insns_per_profile " slope
    print k ".insns_per_call_part " w16 - p16 * slope
    print k ".insns_table_load_" p16 " " cnt[0]
    print k ".insns_table_load_" p8 " " cnt[1]
    print k ".insns_table_load_per_profile " ceil((cnt[0] - cnt[1]) / (p16 - p8))
    if (p32 != "" && (ncalls in cnt)) print k ".insns_table_load_" p32 " " cnt[ncalls]
    if (havecyc) {
        # cycles.awk: the worst input's estimate, and per memory wait state the bound on
        # what it adds (fetched words + literal-pool words)
        c16 = cs = w16c = wsl = 0; ci = -1
        for (i = 0; i < ninputs; i++) {
            a = 2 + 2 * i; b = 3 + 2 * i
            if (!(a in cyc) || !(b in cyc)) { print "bench-metrics.awk: " k ": cycle estimates incomplete" > "/dev/stderr"; exit 1 }
            if (cyc[a] > c16) { c16 = cyc[a]; ci = i }
            s = (cyc[a] - cyc[b]) / (p16 - p8); if (s > cs) cs = s
            if (wsc[a] > w16c) w16c = wsc[a]
            s = (wsc[a] - wsc[b]) / (p16 - p8); if (s > wsl) wsl = s
        }
        print k ".cycles_per_profile_est " ceil(cs)
        print k ".cycles_per_call_" p16 "_est " c16
        print k ".cycles_worst_input " ci
        print k ".cycles_per_profile_per_wait_state " ceil(wsl)
        print k ".cycles_per_call_" p16 "_per_wait_state " w16c
    }
    # osf_table_verify after the 32-profile load (bench_target.c): the CRC covers all of
    # osf_table, whatever the count, so the two are equal
    if ((ncalls + 2) in cnt) {
        print k ".insns_table_verify_" p16 " " cnt[ncalls + 1]
        print k ".insns_table_verify_" p8 " " cnt[ncalls + 2]
    }
    # osf_predict on the 32-profile table, one call per input after the two verify calls
    if (p32 != "" && (ncalls + 3) in cnt) {
        w32 = c32 = w32c = 0
        for (i = 0; i < ninputs; i++) {
            a = ncalls + 3 + i
            if (!(a in cnt) || (havecyc && !(a in cyc))) { print "bench-metrics.awk: " k ": counts of the 32-profile calls incomplete" > "/dev/stderr"; exit 1 }
            if (cnt[a] > w32) w32 = cnt[a]
            if (havecyc && cyc[a] > c32) c32 = cyc[a]
            if (havecyc && wsc[a] > w32c) w32c = wsc[a]
        }
        print k ".insns_per_call_" p32 " " w32
        if (havecyc) {
            print k ".cycles_per_call_" p32 "_est " c32
            print k ".cycles_per_call_" p32 "_per_wait_state " w32c
        }
    }
    if (havehook && tick > 0) { crosscheck(2, "hook_minus_trace_" p16); crosscheck(3, "hook_minus_trace_" p8) }
}
