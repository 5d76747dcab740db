#!/bin/sh
# linearize, fourier-approx, floquet, harmonic-balance end to end: the
# pipeline, both input forms, the hand-written dataset, exact Fourier
# coefficients of a trigonometric polynomial, exit codes and messages.
. "$(dirname "$0")/lib.sh"
B="$DL_BIN"
D="$DL_TOP/datasets"
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }
meta() { sed -n "s/^# $2 = //p" "$1" | head -1; }

# pipeline: linearize | fourier-approx | floquet, and floquet on samples directly
"$B/linearize" --model mathieu --set a=1 --set q=0.5 --set c=0.1 >"$T_TMP/s.ltv"
t_ok $? "linearize --model mathieu"
t_ok "$(grep -c '^[0-9-]' "$T_TMP/s.ltv" | awk '{ print ($1 == 64) ? 0 : 1 }')" "64 samples by default"
"$B/fourier-approx" --order 4 "$T_TMP/s.ltv" >"$T_TMP/f.ltv"
t_ok $? "fourier-approx --order 4"
near "$(meta "$T_TMP/f.ltv" recon_rel_max)" 0 1e-14; t_ok $? "reconstruction error of an order-1 system ~ 0"
"$B/floquet" <"$T_TMP/f.ltv" >"$T_TMP/fl1"; t_ok $? "floquet reads the Fourier stream"
"$B/floquet" "$T_TMP/s.ltv" >"$T_TMP/fl2"; t_ok $? "floquet reads the sampled stream"
"$B/floquet" "$D/mathieu/damped-tongue.ltv" >"$T_TMP/fl3"; t_ok $? "floquet reads the hand-written dataset"
grep -q '^# columns: re_mu im_mu abs_mu re_lambda\[1/s\] im_lambda\[rad/s\] f_hz\[Hz\]' "$T_TMP/fl1"
t_ok $? "floquet columns named as documented"
m1=$(t_col "$T_TMP/fl1" abs_mu | sort -g | tail -1)
m2=$(t_col "$T_TMP/fl2" abs_mu | sort -g | tail -1)
m3=$(t_col "$T_TMP/fl3" abs_mu | sort -g | tail -1)
near "$m1" 1.8357662617 1e-8 && near "$m2" "$m1" 1e-11 && near "$m3" "$m1" 1e-11
t_ok $? "inside the tongue: max |mu| = $m1, same from all three inputs"
near "$(meta "$T_TMP/fl1" liouville_rel_residual)" 0 1e-10; t_ok $? "Liouville residual in the header"
[ "$(meta "$T_TMP/fl1" stable)" = no ]; t_ok $? "stable = no"
# the two monodromy schemes: gauss (default) and the cvode reference
[ "$(meta "$T_TMP/fl1" scheme)" = gauss ]; t_ok $? "scheme = gauss by default"
"$B/floquet" --scheme cvode "$T_TMP/f.ltv" >"$T_TMP/fl4"; t_ok $? "floquet --scheme cvode"
"$B/floquet" --method cvode-bdf "$T_TMP/f.ltv" >"$T_TMP/fl5"; t_ok $? "floquet --method cvode-bdf"
[ "$(meta "$T_TMP/fl4" scheme)" = cvode ] && [ "$(meta "$T_TMP/fl5" scheme)" = cvode ] && [ "$(meta "$T_TMP/fl5" method)" = cvode-bdf ]
t_ok $? "--method implies the cvode scheme, both in the header"
t_col "$T_TMP/fl1" f_hz >"$T_TMP/fg"; t_col "$T_TMP/fl4" f_hz >"$T_TMP/fc"
paste "$T_TMP/fg" "$T_TMP/fc" | awk '{ n++; d = $1 - $2; if (d < 0) d = -d; if (d > 1e-9) bad = 1 } END { exit bad || n != 2 }'
t_ok $? "gauss and cvode frequencies agree to 1e-9 Hz"
t_run "unknown scheme: exit 2" 2 "--scheme rk4: want gauss or cvode" "$B/floquet" --scheme rk4 "$T_TMP/f.ltv"
# issue 10, fault G: y'' + 1000 y' + y = 0 is stable (det Phi = e^{-3142} underflows)
printf '# ltv = fourier\n# ndof = 1\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 1000 1\n' >"$T_TMP/damped.ltv"
for s in gauss cvode; do
	"$B/floquet" --scheme $s "$T_TMP/damped.ltv" >"$T_TMP/dmp"
	[ "$(meta "$T_TMP/dmp" stable)" = yes ] && [ "$(meta "$T_TMP/dmp" liouville_unresolved)" = 1 ]
	t_ok $? "$s: strongly damped y'' + 1000 y' + y: stable = yes, not marginal"
done

# harmonic-balance: same columns, agreement with floquet
"$B/harmonic-balance" -H 8 "$T_TMP/f.ltv" >"$T_TMP/hb"; t_ok $? "harmonic-balance -H 8"
h=$(t_col "$T_TMP/hb" abs_mu | sort -g | tail -1)
near "$h" "$m1" 1e-9; t_ok $? "Hill's max |exp(lambda T)| = $h matches floquet"
"$B/harmonic-balance" --compare 6 "$T_TMP/f.ltv" >"$T_TMP/cmp"; t_ok $? "harmonic-balance --compare"
near "$(t_col "$T_TMP/cmp" max_abs_err | tail -1)" 0 1e-9; t_ok $? "comparison table converges"
"$B/harmonic-balance" -H 1 "$T_TMP/f.ltv" >/dev/null 2>"$T_TMP/warn"
grep -q "too small" "$T_TMP/warn"; t_ok $? "H = 1 warns: too small"
# a mass matrix singular within the period (M = cos 2t): said, with where, and no integrator hint
awk 'BEGIN { pi = atan2(0, -1); print "# ltv = samples"; print "# ndof = 1"; print "# omega = 2";
	print "# columns: t M_1_1 C_1_1 K_1_1 f_1"; for (j = 0; j < 16; j++) { t = j * pi / 16; printf "%.17g %.17g 0 1 0\n", t, cos(2 * t) } }' >"$T_TMP/mc.ltv"
for s in gauss cvode; do
	t_run "floquet --scheme $s: M = cos 2t is singular within the period: exit 3, said" 3 "M(t) is singular within the period" \
		"$B/floquet" --scheme $s "$T_TMP/mc.ltv"
	! grep -q "try --method" "$T_TMP/err"
	t_ok $? "... without the integrator hint"
done
# determinism: timings go to stderr behind --timings, never into the stream
"$B/floquet" "$T_TMP/f.ltv" >"$T_TMP/d1" && "$B/floquet" --timings "$T_TMP/f.ltv" >"$T_TMP/d2" 2>"$T_TMP/dt" \
	&& cmp -s "$T_TMP/d1" "$T_TMP/d2" && grep -q '^floquet: time: integration' "$T_TMP/dt"
t_ok $? "floquet: identical runs give identical bytes; --timings on stderr"
"$B/harmonic-balance" --compare 3 "$T_TMP/f.ltv" >"$T_TMP/d1" && "$B/harmonic-balance" --compare 3 "$T_TMP/f.ltv" >"$T_TMP/d2" \
	&& cmp -s "$T_TMP/d1" "$T_TMP/d2" && ! grep -q secs "$T_TMP/d1"
t_ok $? "harmonic-balance --compare: identical bytes, no timing column"
"$B/linearize" --omega 300 --samples 8 >"$T_TMP/d3.ltv"
t_run "harmonic-balance: H = 1500 on a 3-DOF system: refused before any work" 2 "rows would take about" \
	"$B/harmonic-balance" -H 1500 "$T_TMP/d3.ltv"
"$B/harmonic-balance" --seed-form "$T_TMP/f.ltv" >"$T_TMP/seed"
t_ok "$(t_col "$T_TMP/seed" re_lambda | wc -l | awk '{ print ($1 == 4) ? 0 : 1 }')" "seed form: 4n = 4 eigenvalues"

# fourier-approx on a trigonometric polynomial: K = 3 + 0.5 cos wt - 0.25 sin 2wt, w = 1, 8 samples
awk 'BEGIN { pi = atan2(0, -1); print "# ltv = samples"; print "# ndof = 1"; print "# omega = 1";
	print "# columns: t M_1_1 C_1_1 K_1_1";
	for (j = 0; j < 8; j++) { t = 2 * pi * j / 8; printf "%.17g 1 0 %.17g\n", t, 3 + 0.5 * cos(t) - 0.25 * sin(2 * t) } }' >"$T_TMP/poly.ltv"
"$B/fourier-approx" -n 3 "$T_TMP/poly.ltv" >"$T_TMP/poly.f"; t_ok $? "fourier-approx on a hand-made polynomial"
k0=$(t_col "$T_TMP/poly.f" Kc_1_1 | sed -n 1p); k1=$(t_col "$T_TMP/poly.f" Kc_1_1 | sed -n 2p)
s2=$(t_col "$T_TMP/poly.f" Ks_1_1 | sed -n 3p); k3=$(t_col "$T_TMP/poly.f" Kc_1_1 | sed -n 4p)
near "$k0" 3 1e-15 && near "$k1" 0.5 1e-15 && near "$s2" -0.25 1e-15 && near "$k3" 0 1e-15
t_ok $? "coefficients exact: $k0 $k1 $s2 $k3"

# driveline: the same pipeline, rigid-body drift reported
"$B/linearize" --model 2dof -p "$D/params/supercritical.par" --omega 150 --samples 32 >"$T_TMP/d.ltv"
t_ok $? "linearize --model 2dof"
"$B/floquet" "$T_TMP/d.ltv" >"$T_TMP/d.fl"; t_ok $? "floquet on the 2-dof driveline"
[ -n "$(meta "$T_TMP/d.fl" fixed_mu_1_drift)" ]; t_ok $? "drift of the rigid-body multiplier in the header"

# errors
t_run "unknown option: exit 2" 2 "floquet: unknown option '--bogus'" "$B/floquet" --bogus
t_run "bad --order: exit 2" 2 "fourier-approx: --order x" "$B/fourier-approx" --order x
t_run "driveline without --omega: exit 2" 2 "needs --omega" "$B/linearize" --model 3dof
t_run "unknown model: exit 2" 2 "unknown model" "$B/linearize" --model 4dof --omega 1
t_run "unknown --set key: exit 2" 2 "unknown parameter" "$B/linearize" --model mathieu --set z=1
printf '# ltv = fourier\n# ndof = 1\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n2 0 0 1\n' >"$T_TMP/bad.ltv"
t_run "harmonics out of order: exit 1 with file:line" 1 "bad.ltv:6: k = 2, want 1" "$B/floquet" "$T_TMP/bad.ltv"
printf '# ltv = fourier\n# ndof = 1\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 0 0 1\n' >"$T_TMP/sing.ltv"
t_run "singular mass matrix: exit 3" 3 "singular" "$B/floquet" "$T_TMP/sing.ltv"
t_run "not an LTV stream: exit 1" 1 "no '# ltv" "$B/floquet" "$DL_TOP/datasets/params/supercritical.par"
t_run "Fourier stream into fourier-approx: exit 1" 1 "already a Fourier stream" "$B/fourier-approx" "$T_TMP/f.ltv"
if [ -w /dev/full ]; then
	t_run "write error to /dev/full: exit 4" 4 "write error" sh -c "\"$B/floquet\" \"$T_TMP/f.ltv\" >/dev/full"
fi
"$B/floquet" -o "$T_TMP/nofile" "$T_TMP/sing.ltv" 2>/dev/null
[ ! -e "$T_TMP/nofile" ] && [ -z "$(ls "$T_TMP" | grep nofile)" ]; t_ok $? "no -o file left behind on failure"
"$B/floquet" --help >/dev/null; t_ok $? "--help exits 0"
"$B/harmonic-balance" --version | grep -q "harmonic-balance"; t_ok $? "--version"
# chapter 4 sweeps (scripts/ch4-sweep, mk/ch4.mk): a 3-point curve per method,
# the reduced rows, the star overlay reader and the gnuplot scripts (smoke)
for meth in floquet hill seed; do
	(cd "$DL_TOP" && BIN="$B" NPTS=3 scripts/ch4-sweep "$T_TMP/ch4/curve/super-3dof-$meth.txt")
	t_ok $? "ch4-sweep: 3-point curve, $meth"
done
# the scaling sweeps' file names: a map row, an interleaved Campbell part
(cd "$DL_TOP" && BIN="$B" scripts/ch4-sweep "$T_TMP/sc/map/super-n3-r1.txt" &&
	BIN="$B" scripts/ch4-sweep "$T_TMP/sc/campbell/super-floquet-n4-p1of2.txt" &&
	BIN="$B" scripts/ch4-sweep "$T_TMP/sc/campbell/super-floquet-n4-p0of2.txt")
t_ok $? "ch4-sweep: map row and Campbell parts"
grep -q '^# Omega = 320$' "$T_TMP/sc/map/super-n3-r1.txt" && [ "$(t_col "$T_TMP/sc/map/super-n3-r1.txt" delta0_deg | tr '\n' ' ')" = "0 22.5 45 " ]
t_ok $? "map row 1 of 3: Omega = 320 rad/s, delta0 = 0, 22.5, 45"
[ "$(cat "$T_TMP/sc/campbell/super-floquet-n4-p0of2.txt" "$T_TMP/sc/campbell/super-floquet-n4-p1of2.txt" | t_col /dev/stdin Omega | sort -g | tr '\n' ' ')" = "20 213.3333333 406.6666667 600 " ]
t_ok $? "Campbell parts 0, 1 of 2 interleave into the 4-point grid"
t_run "ch4-sweep: parts must divide the points" 2 "parts dividing N" env BIN="$B" "$DL_TOP/scripts/ch4-sweep" "$T_TMP/sc/campbell/super-floquet-n5-p0of2.txt"
f2=$(t_col "$T_TMP/ch4/curve/super-3dof-floquet.txt" f_2 | head -1)
h2=$(t_col "$T_TMP/ch4/curve/super-3dof-hill.txt" f_2 | head -1)
near "$f2" 127.2011113 1e-6 && near "$h2" "$f2" 1e-6; t_ok $? "delta0 = 0: torsional $f2 Hz, Hill $h2"
d=$(t_col "$T_TMP/ch4/curve/super-3dof-floquet.txt" rigid_drift | tail -1)
awk -v d="$d" 'BEGIN { exit !(d > 0.2 && d < 0.4) }'; t_ok $? "rigid-body drift at 45 deg reported ($d)"
printf '# columns: delta0_deg f_lat_super_hz f_tor_super_hz f_tor_sub_hz f_lat_sub_hz f2c_super_hz\n15 33 110 72 145 110.01\n' >"$T_TMP/t33"
[ "$("$DL_TOP/scripts/ch4-stars" "$T_TMP/t33" super | tr '\n' ' ')" = "15 33 15 110 " ]; t_ok $? "ch4-stars picks the case's f_ columns"
[ -z "$("$DL_TOP/scripts/ch4-stars" "$T_TMP/none" sub)" ]; t_ok $? "ch4-stars: no table, no stars"
if command -v gnuplot >/dev/null; then
	c="$T_TMP/ch4/curve/super-3dof"
	gnuplot -e "fl='$c-floquet.txt'; hill='$c-hill.txt'; seed='$c-seed.txt'; stars='$T_TMP/none'; m=2; out='$T_TMP/n.png'" \
		"$DL_TOP/plots/natfreq.gp" 2>"$T_TMP/gp" && [ -s "$T_TMP/n.png" ]; t_ok $? "natfreq.gp draws"
	awk '!/^#/ && NF { print 300, $0 }' "$c-floquet.txt" >"$T_TMP/map"; echo >>"$T_TMP/map"
	awk '!/^#/ && NF { print 320, $0 }' "$c-floquet.txt" >>"$T_TMP/map"
	gnuplot -e "in='$T_TMP/map'; out='$T_TMP/s.png'" "$DL_TOP/plots/stability.gp" 2>"$T_TMP/gp" && [ -s "$T_TMP/s.png" ]
	t_ok $? "stability.gp draws"
	gnuplot -e "fl='$c-floquet.txt'; out='$T_TMP/c.png'" "$DL_TOP/plots/campbell.gp" 2>"$T_TMP/gp" && [ -s "$T_TMP/c.png" ]
	t_ok $? "campbell.gp draws"
fi
t_done
