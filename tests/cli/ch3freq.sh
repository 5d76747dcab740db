#!/bin/sh
# The critical-frequency chain of mk/ch3-freq.mk on short synthetic runs
# (10 s at 1 kHz): stft -> ridges --summary -> scripts/ch3-freq-table.
# A spin-up to a captured speed wc: twist carries the 2x and 4x shaft
# orders, deltah a short burst at a known lateral frequency.  Checks: the
# torsional median peak equals 2 wc/(2 pi) (seed eq. 3.11) to 0.02 Hz, the
# peak-hold lateral pick finds the burst, the table passes its eq. 3.11
# check; --summary option errors.
. "$(dirname "$0")/lib.sh"
S="$DL_BIN/stft"
R="$DL_BIN/ridges"
T="$DL_TOP/scripts/ch3-freq-table"
STFT="--nperseg 2048 --noverlap 1536 --db --digits 7"   # as mk/ch3-freq.mk

# run CASE WC FLAT: speed ramps to WC rad/s in 3 s, then stays
run() {
	awk -v wc="$2" -v fl="$3" 'BEGIN { pi = 3.14159265358979324; print "# tool = test"; print "# t_end = 10"
		print "# columns: t[s] dthetaL[rad/s] twist[rad] deltah[rad]"
		for (i = 0; i <= 10000; i++) { t = i / 1000
			if (t < 3) { w = wc * t / 3; ph = wc * t * t / 6 } else { w = wc; ph = wc * 1.5 + wc * (t - 3) }
			tw = 1e-3 * sin(2 * ph) + 1e-5 * sin(4 * ph)
			dh = 1e-6 * exp(-(t - 1) ^ 2 / 0.1) * sin(2 * pi * fl * t) + 1e-9 * sin(4 * ph)
			printf "%.6f %.12g %.12g %.12g\n", t, w, tw, dh } }' >"$T_TMP/$1-3dof-d15.txt"
}
run super 300 30.2
run sub 200 150.3
mkdir -p "$T_TMP/freq"
st=0
for c in super sub; do
	case $c in super) tb=63.8:133.98 lb=17.2:36.12 ;; sub) tb=38.85:81.585 lb=76.8:161.28 ;; esac
	in="$T_TMP/$c-3dof-d15.txt"
	"$S" -c twist $STFT -o "$T_TMP/$c-twist.txt" "$in" &&
	"$S" -c deltah $STFT -o "$T_TMP/$c-deltah.txt" "$in" &&
	"$R" --band $tb --speed "$in" --speed-col dthetaL --orders 2,4 --summary median --last 4 \
		-o "$T_TMP/freq/$c-3dof-d15-tor.txt" "$T_TMP/$c-twist.txt" &&
	"$R" --band $lb --speed "$in" --speed-col dthetaL --orders 2,4,6,8 --summary max \
		-o "$T_TMP/freq/$c-3dof-d15-lat.txt" "$T_TMP/$c-deltah.txt" || st=1
done
t_ok $st "stft and ridges --summary run on the synthetic runs"

f=$(t_col "$T_TMP/freq/super-3dof-d15-tor.txt" f)
o2=$(t_col "$T_TMP/freq/super-3dof-d15-tor.txt" order2)
awk -v f="$f" -v o="$o2" 'BEGIN { x = 2 * 300 / (2 * 3.14159265358979324); exit !((f - x) ^ 2 < 0.02 ^ 2 && (o - x) ^ 2 < 0.001 ^ 2) }'
t_ok $? "torsional median peak $f Hz = 2 wc/(2 pi) = 95.493 Hz (eq. 3.11) within 0.02 Hz; order2 $o2"
n=$(t_col "$T_TMP/freq/super-3dof-d15-tor.txt" nframes)
[ "$n" -eq 8 ]
t_ok $? "--last 4: the 8 frames of the last 4 s (hop 0.512 s), got $n"
f=$(t_col "$T_TMP/freq/sub-3dof-d15-tor.txt" f)
awk -v f="$f" 'BEGIN { exit !((f - 400 / (2 * 3.14159265358979324)) ^ 2 < 0.02 ^ 2) }'
t_ok $? "subcritical torsional peak $f Hz = 63.662 Hz within 0.02 Hz"
fl=$(t_col "$T_TMP/freq/super-3dof-d15-lat.txt" f)
tl=$(t_col "$T_TMP/freq/super-3dof-d15-lat.txt" t_pick)
awk -v f="$fl" -v t="$tl" 'BEGIN { exit !((f - 30.2) ^ 2 < 0.05 ^ 2 && t > 0.5 && t < 1.6) }'
t_ok $? "peak-hold lateral pick $fl Hz at t = $tl s: the 30.2 Hz burst at 1 s"
fl=$(t_col "$T_TMP/freq/sub-3dof-d15-lat.txt" f)
awk -v f="$fl" 'BEGIN { exit !((f - 150.3) ^ 2 < 0.05 ^ 2) }'
t_ok $? "subcritical lateral pick $fl Hz: the 150.3 Hz burst"

"$T" 3.3 "$T_TMP"/freq/*-3dof-d15-*.txt >"$T_TMP/table" 2>"$T_TMP/err"
t_ok $? "ch3-freq-table 3.3 assembles the summaries"
grep -q '^# columns: delta0_deg f_lat_super_hz f_tor_super_hz f_tor_sub_hz f_lat_sub_hz ' "$T_TMP/table" &&
	grep -q '^# eq311_check = pass' "$T_TMP/table" &&
	awk '!/^#/ { n++; if ($1 != 15 || ($2 - 30.2) ^ 2 > 0.05 ^ 2 || ($3 - 95.493) ^ 2 > 0.02 ^ 2) bad = 1 } END { exit bad || n != 1 }' "$T_TMP/table"
t_ok $? "table: seed column order, one row for 15 deg, eq. 3.11 check passes"

# ---- --summary options ----
tw="$T_TMP/super-twist.txt"
t_run "--last without --summary: exit 2" 2 "--window and --last need --summary" "$R" --last 3 "$tw"
t_run "--summary bogus: exit 2" 2 "--summary 'mean': want median or max" "$R" --summary mean "$tw"
t_run "--window TO < FROM: exit 2" 2 "--window '5:2'" "$R" --summary median --window 5:2 "$tw"
t_run "--window and --last together: exit 2" 2 "give one of them" "$R" --summary max --window 1: --last 2 "$tw"
t_run "a window with no frame: exit 1" 1 "found no peak in any frame of the window" "$R" --summary median --window 100:200 "$tw"
"$R" --band 63.8:133.98 --summary median --window 5: "$tw" >"$T_TMP/w" && [ "$(t_col "$T_TMP/w" nframes)" -eq 8 ]
t_ok $? "--window 5: takes the frames with centre from 5 s on"
t_done
