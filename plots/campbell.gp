# campbell.gp: Campbell diagram, natural frequencies of the linearised
# 3-DOF driveline against the speed Omega at delta0 = 15 deg (scripts/
# ch4-sweep campbell files, Floquet and Hill), with the 2x and 4x
# excitation lines of the Cardan joints, f = 2 Omega / 2 pi and 4 Omega / 2 pi:
# where a line crosses a mode the joints drive it at resonance.
# usage: gnuplot -e "fl='..'; hill='..'; out='..'; ttl='..'" plots/campbell.gp
if (!exists("fl") || !exists("out")) { print "campbell.gp: set fl and out"; exit status 2 }
if (!exists("ttl")) ttl = fl
set terminal pngcairo size 900,600 font "sans,10"
set output out
set datafile commentschars "#"
set datafile missing "nan"
set title ttl
hillplot = exists("hill") ? sprintf("'%s' using 1:2 every 4 with points pt 6 lc 1 title 'Hill H = 8', '%s' using 1:3 every 4 with points pt 6 lc 2 notitle,", hill, hill) : ""
set grid
set key left top
set xrange [0:600]
set yrange [0:*]
set xlabel "input speed {/Symbol W} [rad/s]"
set ylabel "frequency [Hz]"
plot fl using 1:2 with lines lw 2 lc 1 title "Floquet, lateral", \
     fl using 1:3 with lines lw 2 lc 2 title "Floquet, torsional", @hillplot \
     2 * x / (2 * pi) with lines dt 2 lc rgb "gray40" title "2x: 2{/Symbol W}/2{/Symbol p}", \
     4 * x / (2 * pi) with lines dt 3 lc rgb "gray20" title "4x: 4{/Symbol W}/2{/Symbol p}"
