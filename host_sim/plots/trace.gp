# A simulated drop as osf-trace sees it (like the paper's Figs. 4 and 5): raw riser load
# F(t) and corrected drag q(t_i) F/q (Eq. 15's integrand) per member, t_i and t_f marked.
# gnuplot -e "trace='T.csv'; report='R.csv'; n=3; out='F.png'; ttl='..'" trace.gp
load dir.'/term.gp'
set datafile separator ","
set title ttl
set xlabel "time from line stretch [s]"
set ylabel "load [kN]"
set key inside right top
set yrange [0:*]
# t_i, t_f and q_i per member from the osf-trace report (columns 5, 6, 9)
ti(k) = real(system(sprintf("awk -F, 'NR == %d { print $5 }' '%s'", k + 1, report)))
tf(k) = real(system(sprintf("awk -F, 'NR == %d { print $6 }' '%s'", k + 1, report)))
qi(k) = real(system(sprintf("awk -F, 'NR == %d { print $9 }' '%s'", k + 1, report)))
do for [k=1:n] {
    set arrow k from ti(k), graph 0 to ti(k), graph 1 nohead dt 3 lc k
    set arrow 10+k from tf(k), graph 0 to tf(k), graph 1 nohead dt 2 lc k
}
plot for [k=1:n] trace using 1:(column(5+k)/1000) every ::1 with lines lw 2 lc k title sprintf("F, member %d", k), \
     for [k=1:n] trace using 1:($1 >= ti(k) ? qi(k)*column(5+k)/$2/1000 : 1/0) every ::1 with lines lw 1 dt 2 lc k title sprintf("q(t_i) F/q, member %d", k)
