# plots/spectrogram.gp: spectrogram figures of mk/ch3-freq.mk (seed Figs.
# 3.32-3.46, 3.61-3.72).  Variables: pre (prefix of the stft files
# pre-deltah.txt, pre-twist.txt), rdg (ridges file: torsional ridge f1 and
# the 2x, 4x lines order2, order4: columns 2, 6, 7), out (png), twodof (1: twist panel only),
# ttl; optional fmax (Hz, default 300), small (1: a small figure for docs/).
# The colour ranges come from the maxima over f <= fmax, taken with
# `every ::0::kmax` (the bins k df <= fmax of each frame; df from the stft
# header): the same points as a test on f, without an undefined value per
# point above fmax, which cost gnuplot 0.8 s of a figure's 0.9 s per pass.
if (!exists("fmax")) fmax = 300
if (!exists("small")) small = 0
if (!exists("twodof")) twodof = 0
np = twodof ? 1 : 2
if (small) { set terminal pngcairo size 640, (np == 1 ? 300 : 520) font ",9" } else { set terminal pngcairo size 1000, (np == 1 ? 450 : 820) font ",11" }
set output out
set view map
set pm3d map corners2color c1
unset key
set xlabel "t [s]"
set ylabel "f [Hz]"
set yrange [0:fmax]
set cblabel "PSD [dB]"
# the ridge is drawn where its peak is within 40 dB of the twist maximum
hdr(f, key) = real(system(sprintf("awk '/^# %s = / { print $4; exit }' '%s'", key, f)))
kmax = floor(fmax / hdr(pre . "-twist.txt", "df"))
set yrange [*:*]
stats pre . "-twist.txt" every ::0::kmax u 3 nooutput
twmax = STATS_max
set multiplot layout np, 1 title ttl
do for [i = 1:np] {
	col = (np == 2 && i == 1) ? "deltah" : "twist"
	f = pre . "-" . col . ".txt"
	set yrange [*:*]
	stats f every ::0::kmax u 3 nooutput
	set yrange [0:fmax]
	set cbrange [STATS_max - 120 : STATS_max]
	set zrange [*:STATS_max + 1]
	set cblabel col . " PSD [dB re 1 rad^2/Hz]"
	set title col . ": 2x, 4x shaft-order lines (white, dashed), torsional ridge (black)"
	zl = STATS_max
	splot f u 1:2:3 w pm3d, \
	      rdg u 1:6:(zl) w l lw 1.5 dt 2 lc rgb "white", \
	      rdg u 1:7:(zl) w l lw 1.5 dt 2 lc rgb "white", \
	      rdg u 1:($3 > twmax - 40 ? $2 : NaN):(zl) w l lw 1.5 lc rgb "black"
}
unset multiplot
