#!/bin/sh
# make test's assurance part: run each check, keep its log, print its "assure:" lines and
# append "passed failed" to build/test-summary (like tests/run.sh).
#   assurance.sh kind KIND "MAKE..." FUZZ_SECONDS "fuzz static cover"   checks of one kind
#   assurance.sh prove "KINDS" "MAKE..." 0 prove                        Frama-C EVA per kind
set -u
mode=$1 what=$2 mk=$3 secs=$4 steps=$5
logs=build/assure/logs/$$  # per run: several make test may share the tree
mkdir -p "$logs"
pass=0 fail=0
step() { # name make-arguments...
    name=$1; shift
    log=$logs/$name.log
    # shellcheck disable=SC2086
    if $mk "$@" >"$log" 2>&1; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        grep -vE '^(clang|gcc|cc) ' "$log" | tail -n 40
        echo "assure: $name FAILED (log $log)"
    fi
    grep -E '^assure: ' "$log" || true
}
if [ "$mode" = kind ]; then
    for s in $steps; do
        case $s in
            fuzz) step "fuzz-$what" fuzz-kind FUZZ_RUN_SECONDS="$secs" ;;
            static) step "static-$what" static-kind ;;
            cover) step "cover-$what" cover-kind ;;
        esac
    done
else
    for k in $what; do step "prove-$k" NUMERIC="$k" prove-kind; done
fi
echo "$pass $fail" >>build/test-summary
echo "[assurance $mode $what] $pass passed, $fail failed"
[ "$fail" -eq 0 ]
