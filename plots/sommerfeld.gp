# sommerfeld.gp: torque-speed characteristics Tm_req(Omega) for several
# delta0, log scale, with the drive torque as a line; stable points solid,
# unstable (falling branch: speed multiplier > 1) dotted.
# usage: gnuplot -e "pre='out/ch3/tq/super-d'; ds='5 10 15'; out='f.png'; tm=31.168; ttl='...'" plots/sommerfeld.gp
if (!exists("pre") || !exists("ds") || !exists("out")) { print "sommerfeld.gp: set pre, ds, out"; exit status 2 }
if (!exists("ttl")) ttl = ""
set terminal pngcairo size 900,560 font "sans,10"
set output out
set datafile commentschars "#"
set title ttl
set grid
set logscale y
set xlabel "mean input speed {/Symbol W} [rad/s]"
set ylabel "drive torque sustaining the orbit [N m]"
set key left top
# columns: 1 Omega, 2 Tm_req, 5 stable
plot for [i=1:words(ds)] pre.word(ds,i).'.txt' using 1:($5 > 0.5 ? $2 : 1/0) with lines lw 1.5 lc i title word(ds,i).' deg', \
     for [i=1:words(ds)] pre.word(ds,i).'.txt' using 1:($5 > 0.5 ? 1/0 : $2) with lines lw 1 dt 3 lc i notitle, \
     tm with lines lw 2 lc rgb "black" dt 2 title sprintf("drive torque %.5g N m", tm)
