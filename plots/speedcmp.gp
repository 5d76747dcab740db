# speedcmp.gp: output speed of several runs, all of them (left) and the
# last third of the run, where captured speeds settle (right).
# usage: gnuplot -e "pre='out/ch3/run/super-3dof-d'; ds='10 15 20'; out='f.png'; ttl='...'" plots/speedcmp.gp
if (!exists("pre") || !exists("ds") || !exists("out")) { print "speedcmp.gp: set pre, ds, out"; exit status 2 }
if (!exists("ttl")) ttl = ""
set terminal pngcairo size 1200,500 font "sans,10"
set output out
set datafile commentschars "#"
set multiplot layout 1,2 title ttl
set grid
set xlabel "t [s]"
set ylabel "output speed [rad/s]"
set key left top
# columns: 1 t, 9 dthetaL (simulate)
plot for [d in ds] pre.d.'.txt' using 1:9 every 20 with lines lw 1 title d.' deg'
stats pre.word(ds,1).'.txt' using 1 nooutput
set xrange [STATS_max*2/3:STATS_max]
set autoscale y
set key outside right
plot for [d in ds] pre.d.'.txt' using 1:9 every 5 with lines lw 1 title d.' deg'
unset multiplot
