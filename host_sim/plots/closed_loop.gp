# Closed loop: flight-module prediction error vs R_m / R_m,test, per stage.
# gnuplot -e "mains='CL_m.csv'; drogues='CL_d.csv'; out='F.png'" closed_loop.gp
load dir.'/term.gp'
set datafile separator ","
set multiplot layout 1,2 title "osf-sim closed loop: predicted / simulated peak member load - 1 (one test drop per stage)"
set logscale x
set xrange [0.2:3]
set xtics (0.25, 0.5, 1, 2, 3)
set xlabel "R_m / R_m,test"
set ylabel "prediction error [%]"
set object 1 rect from 0.5, graph 0 to 2, graph 1 fc rgb "#e8f4e8" fs solid 0.6 noborder behind
set cbrange [0.7:1.3]
set cblabel "V_{ls} / V_{test}"
set palette defined (0.7 "blue", 1 "gray40", 1.3 "red")
set yrange [-60:60]
set title "mains (H = 0.5)"
plot mains using 11:(strcol(19) eq "ok" ? 100*$18 : 1/0):($3/83.0) every ::1 with points pt 7 ps 0.8 lc palette notitle, 0 lc rgb "black" notitle, \
     5 dt 2 lc rgb "gray" notitle, -5 dt 2 lc rgb "gray" notitle
set title "drogues (H = 1.8)"
plot drogues using 11:(strcol(19) eq "ok" ? 100*$18 : 1/0):($3/131.0) every ::1 with points pt 7 ps 0.8 lc palette notitle, 0 lc rgb "black" notitle, \
     5 dt 2 lc rgb "gray" notitle, -5 dt 2 lc rgb "gray" notitle
unset multiplot
