# timeresp.gp: seed-style time response of one simulate run, three panels:
# perturbation misalignment deltah [deg], twist [deg], output speed [rad/s].
# usage: gnuplot -e "in='run.txt'; out='fig.png'; ttl='...'" plots/timeresp.gp
# With twodof=1 (2-DOF model: no lateral motion) the first panel shows the
# input speed instead of deltah.  Each curve is drawn through the min/max
# envelope of every second sample (500 Hz of simulate's 1 kHz) over
# `bins` (default 6000) time bins, scripts/envelope: about 7 bins per pixel
# column of the 800-pixel plot, so the picture is that of every sample's
# line (the ripple fills the band it spans) at a tenth of the drawing work.
if (!exists("in") || !exists("out")) { print "timeresp.gp: set in and out"; exit status 2 }
if (!exists("ttl")) ttl = in
set terminal pngcairo size 900,900 font "sans,10"
set output out
set datafile commentschars "#"
deg = 180 / pi
if (!exists("bins")) bins = 6000
envelope = system("dirname '" . ARG0 . "'") . "/../scripts/envelope"
env(c, scale) = sprintf("< awk -v c=%d -v s=%.17g -v nb=%d -v every=2 -f '%s' '%s'", c, scale, bins, envelope, in)
# simulate columns (docs/streams.md): 1 t, 6 twist, 9 dthetaL, 12 deltah
set multiplot layout 3,1 title ttl
set grid
set xlabel "t [s]"
if (exists("twodof") && twodof) {
  set ylabel "input speed [rad/s]"
  plot env(3, 1) using 1:2 with lines lw 0.6 notitle
} else {
  set ylabel "{/Symbol d}_h [deg]"
  plot env(12, deg) using 1:2 with lines lw 0.6 notitle
}
set ylabel "twist {/Symbol j} [deg]"
plot env(6, deg) using 1:2 with lines lw 0.6 lc 2 notitle
set ylabel "output speed [rad/s]"
plot env(9, 1) using 1:2 with lines lw 0.8 lc 3 notitle
unset multiplot
