# Monte Carlo histogram of the peak member load, with its percentiles.
# gnuplot -e "hist='H.csv'; out='F.png'; ttl='..'; p50=..; p90=..; p99=..; p9987=..;
#             tot=N; w=BIN_WIDTH_N; ncol=COLUMN_OF_CLUSTER_MAX" mc_hist.gp
load dir.'/term.gp'
set datafile separator ","
set title ttl
set xlabel "peak opening load [kN]"
set ylabel "probability density [1/kN]"
set style fill solid 0.5 noborder
set key inside right top
set arrow 1 from p50/1000, graph 0 to p50/1000, graph 1 nohead lc rgb "black" dt 2
set arrow 2 from p90/1000, graph 0 to p90/1000, graph 1 nohead lc rgb "black" dt 3
set arrow 3 from p99/1000, graph 0 to p99/1000, graph 1 nohead lc rgb "red" dt 2
set arrow 4 from p9987/1000, graph 0 to p9987/1000, graph 1 nohead lc rgb "red" dt 1
set label 1 sprintf("p50 %.1f kN", p50/1000) at p50/1000, graph 0.95 offset 0.5,0
set label 2 sprintf("p90 %.1f", p90/1000) at p90/1000, graph 0.88 offset 0.5,0
set label 3 sprintf("p99 %.1f", p99/1000) at p99/1000, graph 0.81 offset 0.5,0
set label 4 sprintf("p99.87 %.1f", p9987/1000) at p9987/1000, graph 0.74 offset 0.5,0
plot hist using (($1+$2)/2000):($3/tot/(w/1000)) every ::1 with boxes lc rgb "#4070c0" title "member 1 (percentiles)", \
     hist using (($1+$2)/2000):(column(ncol)/tot/(w/1000)) every ::1 with lines lw 2 lc rgb "red" title "cluster maximum"
