# critical.gp: seed Fig. 3.31, the critical static misalignment delta0
# against the Dg multiple, per parameter set and method, with the bracket
# (lo_deg..hi_deg) as error bars and the seed's visible values (Dg only).
# usage: gnuplot -e "in='out/tables/table-3.2.txt'; out='fig.png'" plots/critical.gp
# Table columns (critical-angle): 1 case, 2 Dg_multiple, 3 delta0_crit_deg,
# 4 method, 5 bracket_deg, 6 lo_deg, 7 hi_deg, 8 t_horizon.
if (!exists("in") || !exists("out")) { print "critical.gp: set in and out"; exit status 2 }
set terminal pngcairo size 800,560 font "sans,10"
set output out
set datafile commentschars "#"
set title "Fig. 3.31: approximate critical {/Symbol d}_0 against nD_g (3-DOF)"
set xlabel "viscous load coefficient, multiple n of D_g"
set ylabel "critical {/Symbol d}_0 [deg]"
set xrange [0.7:3.3]
set xtics 1
set grid
set key top right
sel(c, m) = (strcol(1) eq c && strcol(4) eq m) ? $2 : NaN
# a slight horizontal offset keeps the two methods' error bars apart
plot in index 0 using (sel("supercritical", "bisect") - 0.03):3:6:7 with yerrorlines lw 1.5 pt 7 lc 1 title "supercritical, bisection", \
     in index 0 using (sel("supercritical", "slope") + 0.03):3:6:7 with yerrorlines lw 1.5 pt 5 dt 2 lc 1 title "supercritical, slope", \
     in index 0 using (sel("subcritical", "bisect") - 0.03):3:6:7 with yerrorlines lw 1.5 pt 7 lc 2 title "subcritical, bisection", \
     in index 0 using (sel("subcritical", "slope") + 0.03):3:6:7 with yerrorlines lw 1.5 pt 5 dt 2 lc 2 title "subcritical, slope", \
     '-' using 1:2 with points pt 6 ps 2 lc 1 title "seed, supercritical", \
     '-' using 1:2 with points pt 6 ps 2 lc 2 title "seed, subcritical"
1 11.32
e
1 13
e
