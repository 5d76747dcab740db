# timeresp.gp: seed-style time response of one simulate run, three panels:
# perturbation misalignment deltah [deg], twist [deg], output speed [rad/s].
# usage: gnuplot -e "in='run.txt'; out='fig.png'; ttl='...'" plots/timeresp.gp
# With twodof=1 (2-DOF model: no lateral motion) the first panel shows the
# input speed instead of deltah.
if (!exists("in") || !exists("out")) { print "timeresp.gp: set in and out"; exit status 2 }
if (!exists("ttl")) ttl = in
set terminal pngcairo size 900,900 font "sans,10"
set output out
set datafile commentschars "#"
deg = 180 / pi
# simulate columns (docs/streams.md): 1 t, 6 twist, 9 dthetaL, 12 deltah
set multiplot layout 3,1 title ttl
set grid
set xlabel "t [s]"
if (exists("twodof") && twodof) {
  set ylabel "input speed [rad/s]"
  plot in using 1:3 every 2 with lines lw 0.6 notitle
} else {
  set ylabel "{/Symbol d}_h [deg]"
  plot in using 1:($12*deg) every 2 with lines lw 0.6 notitle
}
set ylabel "twist {/Symbol j} [deg]"
plot in using 1:($6*deg) every 2 with lines lw 0.6 lc 2 notitle
set ylabel "output speed [rad/s]"
plot in using 1:9 every 2 with lines lw 0.8 lc 3 notitle
unset multiplot
