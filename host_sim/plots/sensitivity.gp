# Fig. 6: one profile's extrapolation with V_i and n_fill changed.
# gnuplot -e "curves='S.dat'; rm0=..; ck0=..; out='F.png'; ttl='...'" sensitivity.gp
load dir.'/term.gp'
set title ttl
set logscale x
set xrange [1e-3:0.1]
set format x "10^{%L}"
set xlabel "mass ratio R_m (log)"
set ylabel "opening shock factor C_k"
set key inside left bottom noenhanced
set yrange [0:*]
plot curves index 0 using 1:2 with lines lw 3 lc rgb "black" title columnheader(2), \
     curves index 1 using 1:2 with lines lw 2 lc rgb "black" dt 2 title columnheader(2), \
     curves index 2 using 1:2 with lines lw 2 lc rgb "black" dt 4 title columnheader(2), \
     curves index 3 using 1:2 with lines lw 2 lc rgb "red" dt 2 title columnheader(2), \
     curves index 4 using 1:2 with lines lw 2 lc rgb "red" dt 4 title columnheader(2), \
     "+" using (rm0):(ck0) every ::0::0 with points pt 4 ps 2.5 lw 2 lc rgb "black" title "test point"
