#!/bin/sh
# simulate --drive: the drives' streams, headers and their usage errors.
. "$(dirname "$0")/lib.sh"
S="$DL_BIN/simulate"
P="$DL_TOP/datasets/params"

# the torque drive is today's behaviour, byte for byte
"$S" -p "$P/supercritical.par" --t-end 0.2 >"$T_TMP/a" && "$S" -p "$P/supercritical.par" --drive torque --t-end 0.2 >"$T_TMP/b"
cmp -s "$T_TMP/a" "$T_TMP/b"
t_ok $? "--drive torque: the same bytes as no --drive"
! grep -q '^# drive = ' "$T_TMP/a" && [ "$(grep '^# columns:' "$T_TMP/a" | wc -w)" -eq 20 ]
t_ok $? "torque drive: 18 columns, no drive lines"

"$S" -p "$P/supercritical.par" --drive dc --voltage 5 --t-end 0.2 --rate 100 >"$T_TMP/dc" 2>"$T_TMP/err"
t_ok $? "--drive dc --voltage 5 runs"
grep -q '^# columns: .* Omega_ref\[rad/s\] err\[rad/s\] Va\[V\] ia\[A\] u\[V\] Pel\[W\] Pcu\[W\] Pmech\[W\]$' "$T_TMP/dc"
t_ok $? "dc: the drive's columns after the usual ones"
grep -q '^# drive = dc$' "$T_TMP/dc" && grep -q '^# voltage = 5$' "$T_TMP/dc" && grep -q '^# motor_kt = 22.7$' "$T_TMP/dc" \
	&& grep -q '^# motor_model = quasi-static' "$T_TMP/dc"
t_ok $? "dc: drive, voltage and motor in the header"
[ "$(t_col "$T_TMP/dc" Va | sort -u)" = 5 ]
t_ok $? "dc: Va is the supply voltage throughout"

"$S" -p "$P/supercritical.par" --drive pid --t-end 0.2 --rate 100 >"$T_TMP/pid"
grep -q '^# Kp = 30.65' "$T_TMP/pid" && grep -q '^# # gain rule\|^# gain rule' "$T_TMP/pid" && grep -q '^# ref_accel = 2$' "$T_TMP/pid"
t_ok $? "pid: gains from the rule, the rule's numbers and the reference in the header"
[ "$(t_col "$T_TMP/pid" Va | sort -u)" = 0 ] && [ "$(t_col "$T_TMP/pid" ia | sort -u)" = 0 ]
t_ok $? "pid: Va and ia are 0 (no motor)"
"$S" -p "$P/supercritical.par" --drive pid-dc --set Vmax=10 --t-end 0.5 --rate 100 >"$T_TMP/pdc"
awk '/^# columns:/ { for (i = 3; i <= NF; i++) if ($i ~ /^Va\[/) k = i - 2 } !/^#/ { if ($k > 10 || $k < -10) bad = 1 } END { exit bad }' "$T_TMP/pdc"
t_ok $? "pid-dc: the voltage stays within [-Vmax, Vmax]"

# usage errors
t_run "unknown drive" 2 "--drive bogus: unknown drive (torque, dc, pid, pid-dc, smc, smc-dc)" "$S" --drive bogus
t_run "a gain key with a drive that has none" 2 "unknown parameter 'Kp': a key of --drive pid pid-dc; this run's drive is torque" "$S" --set Kp=3
printf 'Kp = 3\n' >"$T_TMP/g.par"
t_run "a gain key in a file, drive dc" 1 "g.par:1: unknown parameter 'Kp': a key of --drive pid pid-dc; this run's drive is dc" "$S" --drive dc --voltage 3 -p "$T_TMP/g.par"
t_run "negative Vmax (a value out of range: exit 1, as every parameter)" 1 "Vmax = -1 is outside its range" "$S" --drive dc --voltage 3 --set Vmax=-1
t_run "--voltage with --drive torque" 2 "--voltage goes with --drive dc, not --drive torque" "$S" --voltage 3
t_run "--drive dc without --voltage" 2 "--drive dc needs --voltage V" "$S" --drive dc
t_run "--voltage above Vmax" 2 "--voltage 60: above the supply limit Vmax = 48 V" "$S" --drive dc --voltage 60
t_run "--torque with a controller" 2 "--torque, --accel and --no-compensation go with --drive torque" "$S" --drive pid --torque 3
t_run "--ref-accel with a constant drive" 2 "--ref-accel and --ref-max go with a controller" "$S" --drive dc --voltage 3 --ref-accel 1
t_run "PID II on the 2-DOF model" 2 "PID II (Kp2, Ki2, Kd2) needs the 3-DOF model" "$S" --model 2dof --drive pid --set Kp2=1
# the model's domain along the run, checked before the work
t_run "a drift of delta0 below 0 within the run: exit 1 with the time" 1 "leaves [0, 90) deg at t = 10 s" \
	"$S" --set delta0_rate_deg=-1 --t-end 20
tail -n 1 "$T_TMP/out" | grep -q '^# FAILED: delta0(t)'
t_ok $? "... and stdout ends with # FAILED"
t_run "a drift to 90 deg within the run: exit 1" 1 "leaves [0, 90) deg at t = 80 s" "$S" --set delta0_rate_deg=1 --t-end 100
t_done
