#!/bin/sh
# simulate end to end: the stream, its header, exit codes and messages for
# bad command lines and parameter files, no file left behind by -o.
. "$(dirname "$0")/lib.sh"
S="$DL_BIN/simulate"
P="$DL_TOP/datasets/params"

"$S" -p "$P/supercritical.par" --t-end 0.1 >"$T_TMP/a" 2>"$T_TMP/err"
t_ok $? "runs on the supercritical set"
grep -q '^# columns: t\[s\] phi\[rad\] dphi\[rad/s\] delta\[rad\] ddelta\[rad/s\] twist\[rad\] dtwist\[rad/s\] thetaL\[rad\] dthetaL\[rad/s\] Tm\[N\*m\] TL\[N\*m\]' "$T_TMP/a"
t_ok $? "columns named as the issue asks, with units"
[ "$(grep -vc '^#' "$T_TMP/a")" -eq 101 ]
t_ok $? "101 samples for 0.1 s at 1 kHz"
grep -q '^# delta0_deg = 15$' "$T_TMP/a" && grep -Eq '^# Tm = 31.16(8|79+)$' "$T_TMP/a"
t_ok $? "provenance: parameters and drive torque in the header"
[ ! -s "$T_TMP/err" ]
t_ok $? "silent on stderr when nothing is wrong"
awk '!/^#/ && NR > 40 { if ($4 + 0 < 0.2617 || $4 + 0 > 0.2619) bad = 1 } END { exit bad }' "$T_TMP/a"
t_ok $? "delta column is the full misalignment (about 15 deg)"

# torque readings
"$S" --accel 2 --t-end 0.01 | grep -q '^# Tm = 4.88131'
t_ok $? "--accel 2: Tm = 2 (J1+J2+J3) = 4.881 N m"
"$S" --torque 10 --set twist0_deg=1 --t-end 0.01 | grep -q '^# Tm = 6024.652'
t_ok $? "seed eq. 3.6: Tm = T0 - T_Lc with T_Lc = -phi0 kt"
"$S" --torque 10 --set twist0_deg=1 --no-compensation --t-end 0.01 | grep -q '^# Tm = 10$'
t_ok $? "--no-compensation: Tm = T0"

# 2-DOF: delta prescribed, drifting
"$S" --model 2dof --set delta0_rate_deg=-1 --t-end 1 --rate 10 >"$T_TMP/b"
last=$(t_col "$T_TMP/b" delta | tail -n 1)
awk -v d="$last" 'BEGIN { want = (10 - 1) * 3.14159265358979 / 180; exit !(d - want < 1e-12 && want - d < 1e-12) }'
t_ok $? "2dof: delta(t) = delta0 + rate t"

# -o writes atomically; a failed run leaves nothing behind
"$S" --t-end 0.01 -o "$T_TMP/o.txt" && [ -s "$T_TMP/o.txt" ]
t_ok $? "-o FILE writes the file"
"$S" --t-end 5 --max-steps 3 -o "$T_TMP/fail.txt" 2>"$T_TMP/err"
st=$?
[ "$st" -eq 3 ] && [ ! -e "$T_TMP/fail.txt" ] && ! ls "$T_TMP"/fail.txt.tmp* >/dev/null 2>&1 && grep -q 'failed at t = ' "$T_TMP/err"
t_ok $? "integrator failure: exit 3, says at what time, no output file left"
"$S" --t-end 5 --max-steps 3 2>/dev/null | tail -n 1 | grep -q '^# FAILED: integrator'
t_ok $? "on stdout a failed run ends with a '# FAILED:' line"
if [ -w /dev/full ]; then
	t_run "a write error (/dev/full) is an error" 4 "write error" sh -c "'$S' --t-end 0.1 > /dev/full"
fi

# command-line errors: exit 2 with the option named
t_run "unknown option" 2 "simulate: unknown option '--bogus'" "$S" --bogus
t_run "not a number" 2 "--t-end 'abc': not a finite number" "$S" --t-end abc
t_run "negative end time" 2 "--t-end -1: must be positive" "$S" --t-end -1
t_run "torque and accel together" 2 "exclude each other" "$S" --torque 1 --accel 1
t_run "unknown method" 2 "--method rk4" "$S" --method rk4
t_run "unknown model" 2 "--model 4dof: unknown model" "$S" --model 4dof
t_run "--set unknown key" 2 "--set: unknown parameter 'nope'" "$S" --set nope=1
t_run "--set bad value" 1 "--set: kL: '1e7x' is not a finite number" "$S" --set kL=1e7x
t_run "--set out of range" 1 "--set: delta0_deg = 90 is outside its range [0, 90)" "$S" --set delta0_deg=90
t_run "--help exits 0" 0 "" "$S" --help
grep -q '^usage: simulate' "$T_TMP/out"
t_ok $? "--help prints usage on stdout"

# parameter file errors: file, line, key
printf 'L = 3\nkL = -5\n' >"$T_TMP/neg.par"
t_run "negative stiffness names file:line:key" 1 "neg.par:2: kL = -5 is outside its range" "$S" -p "$T_TMP/neg.par"
printf 'L = 3\n\n# c\nL = 4\n' >"$T_TMP/dup.par"
t_run "duplicated key" 1 "dup.par:4: L given twice in this file (first at line 1)" "$S" -p "$T_TMP/dup.par"
printf 'frob = 1\n' >"$T_TMP/unk.par"
t_run "unknown key" 1 "unk.par:1: unknown parameter 'frob'" "$S" -p "$T_TMP/unk.par"
printf 'L = three\n' >"$T_TMP/nan.par"
t_run "value not a number" 1 "nan.par:1: L: 'three' is not a finite number" "$S" -p "$T_TMP/nan.par"
printf 'L = 0\n' >"$T_TMP/zero.par"
t_run "zero length" 1 "zero.par:1: L = 0 is outside its range (0, inf]" "$S" -p "$T_TMP/zero.par"
printf 'L 3\n' >"$T_TMP/syn.par"
t_run "line without =" 1 "syn.par:1: expected 'key = value'" "$S" -p "$T_TMP/syn.par"
t_run "missing parameter file" 1 "cannot open parameter file" "$S" -p "$T_TMP/none.par"
printf 'delta0_deg = 20\n' >"$T_TMP/d20.par"
"$S" -p "$P/supercritical.par" -p "$T_TMP/d20.par" --t-end 0.01 | grep -q '^# delta0_deg = 20$'
t_ok $? "stacked files: the later wins"
"$S" -p "$T_TMP/d20.par" --set delta0_deg=25 --t-end 0.01 | grep -q '^# delta0_deg = 25$'
t_ok $? "--set overrides the files"

# --max-order: CVODE's order cap; the run is the same to the tolerance
"$S" --t-end 2 --rate 10 >"$T_TMP/o12" && "$S" --t-end 2 --rate 10 --max-order 6 >"$T_TMP/o6" \
	&& grep -q '^# max_order = 6$' "$T_TMP/o6" \
	&& grep -v '^#' "$T_TMP/o12" >"$T_TMP/o12.d" && grep -v '^#' "$T_TMP/o6" >"$T_TMP/o6.d" \
	&& paste "$T_TMP/o12.d" "$T_TMP/o6.d" | awk '!/^#/ { d = $3 - $21; if (d < 0) d = -d; if (d > m) m = d } END { exit !(m > 0 && m < 1e-6) }'
t_ok $? "--max-order 6: in the header, dphi within 1e-6 rad/s of the uncapped run (not identical)"
t_run "--max-order above Adams' 12" 2 "--max-order '13': want an integer in 1..12" "$S" --max-order 13
t_run "--max-order above BDF's 5" 2 "--max-order 6: cvode-bdf's orders are 1..5" "$S" --max-order 6 --method cvode-bdf
t_run "--max-order with arkode-erk" 2 "--max-order 4: arkode-erk's order is its table's" "$S" --max-order 4 --method arkode-erk

# C locale whatever the environment says
LC_ALL=de_DE.UTF-8 LC_NUMERIC=de_DE.UTF-8 "$S" --t-end 0.01 --set delta0_deg=12.5 2>/dev/null | grep -q '^# delta0_deg = 12.5$'
t_ok $? "numbers use '.' under a comma locale"
t_done
