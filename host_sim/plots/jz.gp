# Eq. 9: J(Z), its linearization, the fitted and CPAS ranges, and the table test points.
# gnuplot -e "mains='mains_report.csv'; drogues='drogues_report.csv'; out='F.png'" jz.gp
load dir.'/term.gp'
set datafile separator ","
J(z) = z < 0 ? 1 - 1.813*z : 1 - 1.813*z + 1.6522*z**2 - 0.4933*z**3 - 0.1205*z**4
Jq(z) = 1 - 1.813*z + 1.6522*z**2 - 0.4933*z**3 - 0.1205*z**4
set title "Universal scaling function J(Z), Eq. 9"
set xlabel "scaling parameter Z (Eq. 10)"
set ylabel "J(Z) = C_k / C_k(Z = 0)"
set xrange [-0.2:1.0]
set yrange [0:1.5]
set object 1 rect from -0.08, graph 0 to 0.30, graph 1 fc rgb "#dde8ff" fs solid 0.5 noborder behind
set label 1 "CPAS data\n-0.08 < Z < 0.30" at 0.02, 1.4
set arrow 1 from 0.8, graph 0 to 0.8, graph 1 nohead dt 3 lc rgb "gray40"
set label 2 "end of fit, Z = 0.8" at 0.81, 1.2
set samples 400
set key inside right top
plot J(x) with lines lw 3 lc rgb "black" title "J(Z) (Eq. 9; 1 - 1.813 Z for Z < 0)", \
     [-0.2:0] Jq(x) with lines lw 1 dt 2 lc rgb "gray50" title "quartic continued below 0 (not used)", \
     1 - 1.813*x with lines lw 1 dt 4 lc rgb "blue" title "linearized, 1 - 1.813 Z (Eq. 13)", \
     mains using 4:(J($4)) every ::1 with points pt 5 ps 1.3 lc rgb "orange" title "mains test points (Table 1)", \
     drogues using 4:(J($4)) every ::1 with points pt 9 ps 1.3 lc rgb "blue" title "drogues test points (Table 3)"
