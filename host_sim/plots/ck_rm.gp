# C_k vs R_m extrapolation families with their test points (paper Figs. 7 and 9).
# gnuplot -e "curves='C.dat'; points='P.dat'; data='RM_CK.dat'; out='F.png'; ttl='...';
#             xmin=1e-3" ck_rm.gp      (RM_CK.dat: "r_m c_k" of every drop-test row)
load dir.'/term.gp'
n = int(system(sprintf("grep -c '^r_m ' '%s'", curves)))
set title ttl
set logscale x
set xrange [xmin:0.1]
set format x "10^{%L}"
set xlabel "mass ratio R_m (log; curves cut off at R_m = 0.1)"
set ylabel "opening shock factor C_k"
set key outside right top spacing 1.05 font ",9" noenhanced
set yrange [0:*]
# every row of the drop-test CSV as an open square: filled inside = the row made a profile
plot for [i=0:n-1] curves index i using 1:2 with lines lw 2 lc i+1 dt i%4+1 title columnheader(2), \
     for [i=0:n-1] points index i using 1:2 with points pt 5 ps 1.4 lc i+1 notitle, \
     data using 1:2 with points pt 4 ps 2.0 lw 1.5 lc rgb "black" title "every test row"
