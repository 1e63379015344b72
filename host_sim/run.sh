#!/bin/sh
# make run: generate the bundled tables, print the reconstruction reports, predict the
# example line-stretch condition of each stage. Usage: run.sh BIN_DIR DATA_DIR OUT_DIR
set -eu
bin=$1 data=$2 out=$3
for conf in "$data"/mains.conf "$data"/drogues.conf; do
    STAGE= DROPS= UNITS= TOTAL_MASS= MEMBERS= SKIP_INCOMPLETE= V_I_RANGE= RHO_RANGE= GAMMA_MAX=
    V_I= RHO= GAMMA=
    . "$conf"
    skip=""
    [ -n "$SKIP_INCOMPLETE" ] && skip="--skip-incomplete"
    echo "================================================================================"
    echo "== $STAGE: table from $data/$DROPS ($conf)"
    echo "================================================================================"
    "$bin/osf-tablegen" --drops "$data/$DROPS" --units "$UNITS" --stage "$STAGE" \
        --total-mass "$TOTAL_MASS" --members "$MEMBERS" $skip \
        --v-i-range "$V_I_RANGE" --rho-range "$RHO_RANGE" --gamma-max "$GAMMA_MAX" \
        --report "$out/${STAGE}_report.csv" --table "$out/$STAGE.osft" \
        --c-source "$out/${STAGE}_table.c" --c-symbol "osf_${STAGE}_image"
    echo
    echo "== $STAGE: predicted peak member loads at line stretch"
    echo "   V_i = $V_I m/s, rho = $RHO kg/m^3, gamma = $GAMMA rad from the vertical"
    "$bin/osf-predict" --table "$out/$STAGE.osft" --v-i "$V_I" --rho "$RHO" --gamma "$GAMMA" \
        > "$out/${STAGE}_predict.csv"
    awk -F, '
        NR == 1 { printf "%-3s %-9s %-5s %8s %8s %7s %6s %12s %12s  %s\n", "#", "test", "S/N",
                  "R_m", "Z", "J", "C_k", "F_max [N]", "[lbf]", "flags"; next }
        $1 == "envelope" && $2 == "max" { printf "envelope max  %12.1f N (%10.1f lbf), profile %s\n", $3, $3 / 4.4482216152605, $4; next }
        $1 == "envelope" { printf "envelope %-4s %12.1f N (%10.1f lbf)\n", $2, $3, $3 / 4.4482216152605; next }
        { fl = ""; f = $9 + 0
          if (f % 2 >= 1) fl = fl " R_m>cutoff"
          if (f % 4 >= 2) fl = fl " R_m-extrapolated"
          if (f % 8 >= 4) fl = fl " Z<fit"
          if (f % 16 >= 8) fl = fl " Z>=fit"
          printf "%-3s %-9s %-5s %8.5f %8.5f %7.4f %6.4f %12.1f %12.1f %s\n", $1, $2, $3, $4,
                 $5, $6, $7, $8, $8 / 4.4482216152605, fl }' "$out/${STAGE}_predict.csv"
    echo "   (CSV: $out/${STAGE}_predict.csv; table: $out/$STAGE.osft; report: $out/${STAGE}_report.csv)"
    echo
done
