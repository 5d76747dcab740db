# drivetime.gp: time response of one controlled spin-up (seed Figs. 6.3-6.5,
# 7.9, 7.12), one panel per row: perturbation misalignment deltah [deg],
# twist [deg], output speed with the reference [rad/s], and
#   motor=0 (drive pid):    the drive power Pin = Tm dphi [kW];
#   motor=1 (drive pid-dc): the speed error e1 = Omega_ref - dphi [rad/s] and
#                           the motor voltage Va [V] with Pin [kW] on y2.
# Pin swings with the 2x ripple; its 0.2 s block means (mean of 40 samples)
# are drawn as black dots.
# usage: gnuplot -e "in='run.txt'; out='fig.png'; ttl='...'; motor=0; res=400.9" plots/drivetime.gp
# res (optional): the resonance speed Omega_r, drawn dashed.
# The output speed is drawn twice: the raw samples (grey dots: at 200 Hz the
# 2x ripple aliases, but the dots fill its envelope) and 0.2 s means from the
# output angle (line: (thetaL(t) - thetaL(t - 0.2)) / 0.2).
if (!exists("in") || !exists("out")) { print "drivetime.gp: set in and out"; exit status 2 }
if (!exists("ttl")) ttl = in
if (!exists("motor")) motor = 0
set terminal pngcairo size 900, (motor ? 1250 : 1050) font "sans,10"
set output out
set datafile commentschars "#"
deg = 180 / pi
# simulate columns (docs/streams.md): 1 t, 3 dphi, 6 twist, 8 thetaL, 9 dthetaL,
# 12 deltah, 16 Pin, 19 Omega_ref, 20 err, 21 Va
tp = 1e30; p = 0
mean(t, th) = (m_ = (t > tp) ? (th - p) / (t - tp) : NaN, tp = t, p = th, m_)
# block mean of 40 samples, NaN between block ends
bs = 0; bk = 0
blk(x) = (bs = bs + x, bk = bk + 1, bk >= 40 ? (b_ = bs / bk, bs = 0, bk = 0, b_) : NaN)
set multiplot layout (motor ? 5 : 4),1 title ttl
set grid
set xlabel "t [s]"
set lmargin 12
set ylabel "{/Symbol d}_h [deg]"
plot in using 1:($12*deg) with lines lw 0.5 notitle
set ylabel "twist {/Symbol j} [deg]"
plot in using 1:($6*deg) with lines lw 0.5 lc 2 notitle
set ylabel "output speed [rad/s]"
set key left top opaque
if (exists("res")) set arrow 1 from graph 0, first res to graph 1, first res nohead dt 2 lc rgb "gray40"
plot in using 1:9 every 2 with dots lc rgb "gray60" title "samples", \
     in using 1:19 with lines lw 1.5 dt 2 lc rgb "red" title "{/Symbol W}_{ref}", \
     in using 1:(mean($1,$8)) every 40 with lines lw 1.5 lc rgb "black" title "0.2 s mean"
unset arrow 1
if (motor) {
  set ylabel "e_1 = {/Symbol W}_{ref} - d{/Symbol f}/dt [rad/s]"
  plot in using 1:20 with lines lw 0.5 lc 4 notitle
  set ylabel "V_a [V]"
  set y2label "P_{in} [kW]"
  set y2tics
  set ytics nomirror
  plot in using 1:($16/1000) axes x1y2 with lines lw 0.4 lc rgb "gray70" title "P_{in} = T_m d{/Symbol f}/dt", \
       in using 1:(blk($16)/1000) axes x1y2 with points pt 7 ps 0.15 lc rgb "black" title "P_{in}, 0.2 s mean", \
       in using 1:21 with lines lw 1 lc 6 title "V_a"
} else {
  set ylabel "P_{in} = T_m d{/Symbol f}/dt [kW]"
  plot in using 1:($16/1000) with lines lw 0.5 lc 6 title "samples", \
       in using 1:(blk($16)/1000) with points pt 7 ps 0.15 lc rgb "black" title "0.2 s mean"
}
unset multiplot
