# voltcmp.gp: output speed of constant-voltage spin-ups (seed Figs. 7.2-7.6),
# one curve per supply voltage, left; right, one of
#   tab='table.txt' (scripts/drive-table): the final mean speed of each run
#                   against V, the motor/load equilibrium w_eq(V) and the
#                   resonance speed: the verdicts at a glance;
#   zoom=1:         the speeds near the resonance, 0.6..1.05 Omega_r, first 15 s.
# Speeds are 0.2 s means from the output angle, (thetaL(t) - thetaL(t - 0.2)) / 0.2,
# free of the aliased 2x ripple of the 200 Hz samples.
# usage: gnuplot -e "pre='out/drives/run/dc-sub-d12-v'; vs='5 6 7'; out='f.png'; ttl='...'; res=244.0; tab='out/drives/table.txt'" plots/voltcmp.gp
# res: the resonance speed Omega_r [rad/s], drawn dashed.
if (!exists("pre") || !exists("vs") || !exists("out") || !exists("res")) { print "voltcmp.gp: set pre, vs, out, res"; exit status 2 }
if (!exists("ttl")) ttl = ""
if (!exists("zoom")) zoom = 0
set terminal pngcairo size 1200,500 font "sans,10"
set output out
set datafile commentschars "#"
# columns: 1 t, 8 thetaL (simulate); 200 Hz samples, every 40 = 0.2 s
tp = 1e30; p = 0
mean(t, th) = (m_ = (t > tp) ? (th - p) / (t - tp) : NaN, tp = t, p = th, m_)
set multiplot layout 1,2 title ttl
set grid
set xlabel "t [s]"
set ylabel "output speed, 0.2 s mean [rad/s]"
set key right bottom opaque
set yrange [0:*]
plot for [v in vs] pre.v.'.txt' using 1:(mean($1,$8)) every 40 with lines lw 1.2 title v.' V', \
     res with lines dt 2 lc rgb "gray30" title "{/Symbol W}_r"
if (zoom) {
  set yrange [0.6*res:1.05*res]
  set xrange [0:15]
  set key right bottom opaque
  plot for [v in vs] pre.v.'.txt' using 1:(mean($1,$8)) every 40 with lines lw 1.2 title v.' V', \
       res with lines dt 2 lc rgb "gray30" title "{/Symbol W}_r"
} else {
  if (!exists("tab")) { print "voltcmp.gp: set tab or zoom=1"; exit status 2 }
  # table (its first data set) columns: 1 run, 4 V, 6 w_eq, 7 final, 8 verdict
  runpre = pre[strstrt(pre, "/dc-") + 1:*]
  sel(c) = (strcol(1)[1:strlen(runpre)] eq runpre) ? column(c) : NaN
  set xlabel "supply voltage V [V]"
  set ylabel "speed [rad/s]"
  set key left top opaque
  set autoscale x
  set offsets graph 0.05, graph 0.05, 0, 0
  plot tab index 0 using (sel(4)):(sel(6)) with linespoints dt 3 lc rgb "gray40" pt 6 title "motor/load equilibrium w_{eq}", \
       tab index 0 using (sel(4)):(sel(7)) with points pt 7 ps 1.2 lc rgb "red" title "final mean speed", \
       res with lines dt 2 lc rgb "gray30" title "{/Symbol W}_r"
}
unset multiplot
