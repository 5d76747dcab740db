# natfreq.gp: seed Figs. 4.1-4.4, natural frequencies of the linearised
# driveline against delta0 (scripts/ch4-sweep curve files), Floquet, Hill
# and the seed's single-harmonic form, with the critical frequencies of seed
# Table 3.3 / 3.4 as stars when scripts/ch4-stars found any.  Lower panel:
# |f - f_floquet| of Hill and of the seed form, per mode (log scale).
# usage: gnuplot -e "fl='..'; hill='..'; seed='..'; stars='..'; m=2; out='..'; ttl='..'" plots/natfreq.gp
#   m: elastic modes in the files (2 for 3-DOF, 1 for 2-DOF)
if (!exists("fl") || !exists("hill") || !exists("seed") || !exists("out") || !exists("m")) {
  print "natfreq.gp: set fl, hill, seed, m and out"; exit status 2 }
if (!exists("ttl")) ttl = fl
if (!exists("stars")) stars = ""
have_stars = (strlen(stars) > 0 && system(sprintf("test -s '%s'; echo $?", stars)) eq "0")
set terminal pngcairo size 900,800 font "sans,10"
set output out
set datafile commentschars "#"
set datafile missing "nan"
starplot = have_stars ? sprintf(", '%s' using 1:2 with points pt 3 ps 2 lc rgb 'black' title 'critical frequencies (Table 3.3/3.4)'", stars) : ""
w = 2 * m + 3    # columns of one file: x, m f, m re_lambda, max_abs_mu, rigid_drift
join(a, b) = sprintf("< awk '!/^#/ && NF { if (FNR == NR) r[++i] = $0; else print r[++j], $0 }' '%s' '%s'", a, b)
set multiplot layout 2,1 title ttl
set grid
# left, between the lateral and torsional curves: the critical-frequency
# stars fall from about 110 Hz at 15 deg to 70 Hz at 40 deg on the right
set key at graph 0.02, graph 0.52 left top box opaque font ",8"
set lmargin 12
set rmargin 4
set xrange [0:45]
set xlabel "static misalignment {/Symbol d}_0 [deg]"
set ylabel "natural frequency [Hz]"
set size 1,0.62
set origin 0,0.36
plot for [k=1:m] fl using 1:(column(1 + k)) with lines lw 2 lc k title sprintf("Floquet, mode %d", k), \
     for [k=1:m] hill using 1:(column(1 + k)) every 8 with points pt 6 ps 0.9 lc k title sprintf("Hill H = 8, mode %d", k), \
     for [k=1:m] seed using 1:(column(1 + k)) with lines dt 2 lw 1.5 lc k + 2 title sprintf("seed form, mode %d", k) @starplot
set size 1,0.36
set origin 0,0
set logscale y
set format y "10^{%L}"
set key left top box opaque font ",8"
set ylabel "|f - f_{Floquet}| [Hz]"
plot for [k=1:m] join(fl, hill) using 1:(abs(column(w + 1 + k) - column(1 + k)) + 1e-14) with lines lw 1 lc k title sprintf("Hill, mode %d", k), \
     for [k=1:m] join(fl, seed) using 1:(abs(column(w + 1 + k) - column(1 + k)) + 1e-14) with lines dt 2 lw 1.5 lc k + 2 title sprintf("seed, mode %d", k)
unset multiplot
