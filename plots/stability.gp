# stability.gp: stability map of the linearised 3-DOF driveline over
# (Omega, delta0) (assembled scripts/ch4-sweep stab files: Omega, then the
# sweep's columns; one block per Omega).  Left: the largest growth rate of
# the elastic modes, max Re lambda = ln max |mu| / T [1/s] (stable below 0;
# contour at 0 when reached).  Not max |mu| itself: with T = pi / Omega,
# |mu| -> 1 as Omega grows for any fixed damping, which hides the damping.
# Right: the rigid-body pair's drift max |mu - 1|, log10, which theory puts
# at 0 (docs/ch4.md: q0(t) is not an exact solution).
# usage: gnuplot -e "in='..'; out='..'; ttl='..'" plots/stability.gp
if (!exists("in") || !exists("out")) { print "stability.gp: set in and out"; exit status 2 }
if (!exists("ttl")) ttl = in
set terminal pngcairo size 1200,520 font "sans,10"
set output out
set datafile commentschars "#"
set datafile missing "nan"
set multiplot layout 1,2 title ttl
set view map
set pm3d map interpolate 2,2
set xlabel "input speed {/Symbol W} [rad/s]"
set ylabel "static misalignment {/Symbol d}_0 [deg]"
set xrange [*:*] noextend
set yrange [*:*] noextend
set palette rgbformulae 33,13,10
# columns: 1 Omega, 2 delta0, 3,4 f, 5,6 re_lambda, 7 max_abs_mu, 8 rigid_drift
set title "elastic modes: max Re {/Symbol l} [1/s]"
set contour base
set cntrparam levels discrete 0
mre(a, b) = a > b ? a : b
splot in using 1:2:(mre($5, $6)) with pm3d notitle, in using 1:2:(mre($5, $6)) nosurface with lines lc rgb "white" lw 2 notitle
unset contour
set title "rigid-body pair: log_{10} max |{/Symbol m} - 1|"
splot in using 1:2:(log10($8 + 1e-16)) with pm3d notitle
unset multiplot
