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
t_done
