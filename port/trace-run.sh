#!/bin/sh
# trace-run.sh ELF RANGES TRACE TOOLPREFIX CMD... - run ELF under its emulator (CMD, which
# ends in what precedes the ELF) with one log line per executed instruction, restricted to
# the code ranges in RANGES (fsw-ranges.awk) and the first instruction of osf_bench_mark.
# Writes the log to TRACE and prints the marker's address (for insn-count.awk's -v mark).
set -u
elf=$1 ranges=$2 trace=$3 tool=$4
shift 4
mark=$("${tool}nm" "$elf" | awk '$3 == "osf_bench_mark" { print $1 }')
[ -n "$mark" ] || { echo "trace-run.sh: no osf_bench_mark in $elf" >&2; exit 1; }
mark=$(printf '0x%x' $((0x$mark & ~1))) # Thumb: the symbol's low bit is not in the PC
filter="$(paste -sd, "$ranges"),$mark+1"
# one instruction per translation block: -singlestep up to QEMU 8.0, then an accel option
if "$1" -help 2>/dev/null | grep -q -- '^-singlestep'; then
    one="-singlestep"
else
    one="-accel tcg,one-insn-per-tb=on"
fi
# shellcheck disable=SC2086 # $one is an option list
if ! timeout "${PORT_TIMEOUT:-300}" "$@" "$elf" $one -d exec,nochain -dfilter "$filter" \
    -D "$trace" >/dev/null 2>&1; then
    echo "trace-run.sh: trace run of $elf failed" >&2
    rm -f "$trace"
    exit 1
fi
echo "$mark"
