#!/bin/sh
# sommerfeld and linearize --about orbit end to end.
. "$(dirname "$0")/lib.sh"
S="$DL_BIN/sommerfeld"
P="$DL_TOP/datasets/params"

"$S" -p "$P/supercritical.par" --set delta0_deg=15 --from 340 --to 350 --step 5 >"$T_TMP/a" 2>"$T_TMP/err"
t_ok $? "a three-point torque-speed curve"
grep -q '^# columns: Omega\[rad/s\] Tm_req\[N\*m\] speed_mu\[1\] max_abs_mu\[1\] stable\[1\] iterations\[1\]' "$T_TMP/a"
t_ok $? "columns named with units"
[ "$(grep -vc '^#' "$T_TMP/a")" -eq 3 ]
t_ok $? "one row per speed"
# capture between 345 and 350 rad/s for the seed torque (simulate: 347.29 rad/s)
awk '/^# capture_Omega = / { exit !($4 > 346.5 && $4 < 348) }' "$T_TMP/a"
t_ok $? "predicted capture speed within 1 rad/s of the simulated 347.3"
t_run "bad range" 2 "want 0 < --from <= --to" "$S" --from 10 --to 5
t_run "bad step" 2 "--step -1: must be positive" "$S" --step -1
t_run "not a number" 2 "--torque 'x': not a finite number" "$S" --torque x
if [ -w /dev/full ]; then
	t_run "write error" 4 "write error" sh -c "'$S' --from 300 --to 300 > /dev/full"
fi

# linearising about the orbit: the rigid-body multiplier is exactly 1
"$DL_BIN/linearize" -p "$P/supercritical.par" --set delta0_deg=15 --omega 347 --about orbit --samples 32 \
	| "$DL_BIN/floquet" >"$T_TMP/f"
t_ok $? "linearize --about orbit | floquet"
awk '/^# fixed_mu_1_drift = / { d = $4 < 0 ? -$4 : $4; exit !(d < 1e-8) }' "$T_TMP/f"
t_ok $? "about the orbit the phase multiplier drifts by less than 1e-8"
"$DL_BIN/linearize" -p "$P/supercritical.par" --set delta0_deg=15 --omega 347 --samples 32 | "$DL_BIN/floquet" >"$T_TMP/g"
awk '/^# fixed_mu_1_drift = / { d = $4 < 0 ? -$4 : $4; exit !(d > 1e-3) }' "$T_TMP/g"
t_ok $? "about the steady spin (the seed's reference) it does not (drift > 1e-3)"
t_run "--about orbit excludes --torque" 2 "drop --torque" "$DL_BIN/linearize" --omega 300 --about orbit --torque 5
t_run "--about bad" 2 "--about x: want steady or orbit" "$DL_BIN/linearize" --omega 300 --about x

# orbits under the DC motor: V_req against the quasi-static V_line, and the capture at --voltage
"$DL_BIN/sommerfeld" -p "$P/supercritical.par" --set delta0_deg=25 --drive dc --voltage 5 --from 200 --to 220 --step 10 >"$T_TMP/v"
t_ok $? "sommerfeld --drive dc --voltage 5"
grep -q '^# columns: .* V_req\[V\] V_line\[V\]$' "$T_TMP/v" && grep -q '^# drive = dc$' "$T_TMP/v"
t_ok $? "dc: V_req and V_line columns, the drive in the header"
awk '!/^#/ { d = $7 - $8; if (d < 0) d = -d; if (d > 1e-3 * $7) bad = 1; n++ } END { exit bad || n != 3 }' "$T_TMP/v"
t_ok $? "dc at 200-220 rad/s, 25 deg: V_req and the motor line of the torque drive's Tm_req agree to 0.1 %"
awk '/^# capture_Omega = / { exit !($4 > 200 && $4 < 210) }' "$T_TMP/v"
t_ok $? "5 V is captured between 200 and 210 rad/s (V_req crosses 5 V there)"
# the 40-degree supercritical curve through its resonance, as figures-sommerfeld
# runs it: it failed at 328 rad/s (a trial step's period failed after the
# residual was at the noise floor), and without the secant predictor and the
# floor rule its resonance points took 20-46 Newton iterations
"$S" -p "$P/supercritical.par" --set delta0_deg=40 --from 20 --to 600 --step 4 >"$T_TMP/d40" 2>"$T_TMP/d40.err"
t_ok $? "40 deg, 20..600 rad/s: the whole curve ($(head -c 200 "$T_TMP/d40.err"))"
awk '!/^#/ { n++; if ($6 > m) m = $6 } END { exit !(n == 146 && m <= 10) }' "$T_TMP/d40"
t_ok $? "40 deg: 146 speeds, at most 10 Newton iterations at any"
awk '!/^#/ && $1 == 328 { exit !($2 > 803.72 && $2 < 803.74) }' "$T_TMP/d40"
t_ok $? "40 deg: Tm_req(328 rad/s) = 803.73 N m (the point that failed; 803.7292985567886 by the code of b5b390a, which got through it)"
t_run "sommerfeld --drive pid refused" 2 "the orbits are those of a constant torque or a constant voltage" "$DL_BIN/sommerfeld" --drive pid
t_done
