# smccmp.gp: two controllers' runs side by side (seed Figs. 6.8, 6.9, 7.11,
# 7.14, 7.15): the output speed error dthetaL - Omega_ref, and a second
# panel (p2 = 16: input power Pin = Tm dphi [W]; p2 = 21: motor voltage Va [V]).
# usage: gnuplot -e "a='pid.txt'; b='smc.txt'; na='PID I'; nb='SMC/LQR'; p2=16; out='fig.png'; ttl='...'" plots/smccmp.gp
if (!exists("a") || !exists("b") || !exists("out")) { print "smccmp.gp: set a, b and out"; exit status 2 }
if (!exists("ttl")) ttl = ""
if (!exists("p2")) p2 = 16
set terminal pngcairo size 900,700 font "sans,10"
set output out
set datafile commentschars "#"
# simulate columns (docs/streams.md): 1 t, 9 dthetaL, 16 Pin, 19 Omega_ref, 21 Va
set multiplot layout 2,1 title ttl
set grid
set xlabel "t [s]"
set ylabel "output speed error [rad/s]"
plot a using 1:($9 - $19) every 4 with lines lw 0.6 title na, \
     b using 1:($9 - $19) every 4 with lines lw 0.6 title nb
set ylabel (p2 == 21 ? "motor voltage V_a [V]" : "input power T_m d{/Symbol f}/dt [W]")
plot a using 1:p2 every 4 with lines lw 0.6 title na, \
     b using 1:p2 every 4 with lines lw 0.6 title nb
unset multiplot
