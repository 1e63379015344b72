#!/bin/sh
# check-bitident.sh TARGET-KIND:KIND... - the same numeric kind gives the same bits on every
# target: each target's "digest" lines (tests/target/test_target.c) equal the host's
# (build/host-<kind>/target-suite). Appends "passed failed" to build/test-summary, with the
# counts of those host runs themselves.
set -u
. port/counts.sh
pass=0 fail=0
for kind in $(for pair in "$@"; do echo "${pair##*:}"; done | sort -u); do
    add_counts "build/host-$kind/target-suite/test_target.log"
done
for pair in "$@"; do
    tk=${pair%%:*} kind=${pair##*:}
    want=build/host-$kind/target-suite/test_target.log
    got=build/$tk/tests/test_target.log
    if [ -s "$want" ] && [ -s "$got" ] && [ -n "$(grep '^digest ' "$want")" ] &&
        [ "$(grep '^digest ' "$want")" = "$(grep '^digest ' "$got")" ]; then
        echo "[$tk] results bit-identical to x86-64 $kind ($(grep '^digest all' "$got"))"
        pass=$((pass + 1))
    else
        echo "[$tk] FAIL: results differ from x86-64 $kind:"
        diff "$want" "$got" | grep digest
        fail=$((fail + 1))
    fi
done
append_summary
[ "$fail" -eq 0 ]
