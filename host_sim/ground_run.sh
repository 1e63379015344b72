#!/bin/sh
# make run, ground part (issue 6): a simulated drop -> osf-trace -> osf-tablegen -> closed
# loop over line-stretch altitude and speed; figures with gnuplot. Usage: ground_run.sh BIN OUT
set -eu
bin=$1 out=$2
g=$out/ground
mkdir -p "$g"
say() { printf '%s\n' "$*"; }
say "================================================================================"
say "== ground analysis (issue 6): outputs in $g"
say "================================================================================"
for st in mains drogues; do
    case $st in
        mains) n=3 alts=500,1000,2000,3000,4000,5000,6000,7000,8000,9000,10000,11000 ;;
        drogues) n=2 alts=500,1500,3000,4500,5000,6000,7500,9000,10500,12000 ;;
    esac
    "$bin/osf-sim" --stage $st --trace "$g/sim_$st.csv" --meta "$g/sim_${st}_meta.csv" \
        --truth "$g/sim_${st}_truth.csv" > /dev/null
    "$bin/osf-trace" --trace "$g/sim_$st.csv" --meta "$g/sim_${st}_meta.csv" --units si \
        --out "$g/sim_${st}_summary.csv" --report "$g/sim_${st}_trace_report.csv"
    "$bin/osf-tablegen" --drops "$g/sim_${st}_summary.csv" --units si --stage $st \
        --total-mass 9072 --members $n --v-i-range 20,400 --rho-range 0.1,1.3 \
        --gamma-max 1.5707963267948966 --report "$g/sim_${st}_tablegen_report.csv" \
        --table "$g/sim_$st.osft" --quiet
    "$bin/osf-sim" --stage $st --table "$g/sim_$st.osft" --sweep-alt $alts \
        --sweep-v 0.7,0.85,1,1.15,1.3 --sweep-mass 0.5,0.7,1 --report "$g/closed_loop_$st.csv"
done
