#!/bin/sh
# critical-angle and scripts/sweep end to end, kept short: the spin-ups
# start at 370 rad/s just below the supercritical resonance (400.8 rad/s)
# with a 10 s horizon and coarse tolerances, so that every run takes a
# fraction of a second even under the sanitizers.  The numbers of Table 3.2
# come from `make table-3.2` (docs/critical-angle.md), not from here.
. "$(dirname "$0")/lib.sh"
C="$DL_BIN/critical-angle"
P="$DL_TOP/datasets/params"
FAST="--speed-init 370 --rtol 1e-7 --atol 1e-10"

# bisection: table, header, bracket
"$C" --method bisect -p "$P/supercritical.par" $FAST --t-end 10 --tol-deg 3 --dg-multiples 1,2 >"$T_TMP/b" 2>"$T_TMP/err"
t_ok $? "bisect runs on the supercritical set"
grep -q '^# columns: case Dg_multiple delta0_crit_deg method bracket_deg lo_deg hi_deg t_horizon\[s\] omega_r\[rad/s\] runs$' "$T_TMP/b"
t_ok $? "columns named as the issue asks, no run times among them"
grep -q '^# t_horizon = 10$' "$T_TMP/b" && grep -q '^# rule: passage when the mean output speed' "$T_TMP/b"
t_ok $? "the horizon and the rule are in the header"
[ "$(grep -vc '^#' "$T_TMP/b")" -eq 2 ]
t_ok $? "one row per Dg multiple"
awk '!/^#/ && NF { if ($1 != "supercritical" || $4 != "bisect") bad = 1
	if (!($6 <= $3 && $3 <= $7)) bad = 1          # crit inside [lo, hi]
	d = $5 - ($7 - $6); if (d > 1e-12 || d < -1e-12) bad = 1
	if ($5 > 3) bad = 1                             # bracket within the tolerance
	if ($8 != 10) bad = 1 } END { exit bad }' "$T_TMP/b"
t_ok $? "rows: case name, crit inside its bracket, bracket_deg = hi - lo <= tol, horizon"
awk '!/^#/ && NF { v[++n] = $3 } END { exit !(n == 2 && v[2] < v[1]) }' "$T_TMP/b"
t_ok $? "a larger viscous load lowers the critical angle (seed's trend)"
[ ! -s "$T_TMP/err" ]
t_ok $? "silent on stderr without --progress"
"$C" --method bisect -p "$P/supercritical.par" $FAST --t-end 10 --tol-deg 3 --dg-multiples 1,2 --timings >"$T_TMP/b2" 2>"$T_TMP/err"
cmp -s "$T_TMP/b" "$T_TMP/b2" && [ "$(grep -c ' s CPU, .* s wall$' "$T_TMP/err")" -eq 2 ]
t_ok $? "identical runs give identical bytes; --timings: one line per row on stderr only"

# a start around a guess ends in the same leaf with fewer runs (lib/critical.h section 4)
"$C" --method bisect -p "$P/supercritical.par" $FAST --t-end 10 --tol-deg 3 --dg-multiples 1,2 --guess-deg 7.9 >"$T_TMP/g"
t_ok $? "bisect --guess-deg runs"
[ "$(grep -v '^#' "$T_TMP/b" | cut -d' ' -f1-9)" = "$(grep -v '^#' "$T_TMP/g" | cut -d' ' -f1-9)" ]
t_ok $? "--guess-deg: the same rows as the full bracket (all but runs)"
grep -v '^#' "$T_TMP/b" >"$T_TMP/rb"
grep -v '^#' "$T_TMP/g" | paste -d' ' "$T_TMP/rb" - | awk 'NF { n++; if (!($20 < $10)) bad = 1 } END { exit bad || n != 2 }'
t_ok $? "--guess-deg: fewer runs"
grep -q '^# start = leaves around --guess-deg 7.9' "$T_TMP/g"
t_ok $? "--guess-deg: the start is in the header"
# the orbit criterion's root by Brent (GSL) from two nodes: its leaf, its ends verified
"$C" --method orbit --model 2dof -p "$P/supercritical.par" --lo-deg 8 --hi-deg 11 --tol-deg 1 --bracket-from-orbit >"$T_TMP/o"
t_ok $? "orbit --bracket-from-orbit runs"
awk '/^# Tm = / { Tm = $4 }
	/orbit: lo .* around the orbit criterion.s root .*\(3 peak searches\)$/ { p1 = $12; p2 = $22 }
	!/^#/ && NF { k = ($6 - 8) / 0.75; if ($5 != 0.75 || k != int(k)) bad = 1; if ($10 != 5) bad = 1 }
	END { exit bad || !(p1 < Tm && Tm < p2) }' "$T_TMP/o"
t_ok $? "--bracket-from-orbit: a leaf of [8, 11] (width 0.75), peak below Tm at lo, above at hi; 3 + 2 peak searches"

# slope: a fast drift, a short tail
"$C" --method slope -p "$P/supercritical.par" $FAST --drift -1 --block 0.5 --after 3 >"$T_TMP/s" 2>"$T_TMP/err"
t_ok $? "slope runs"
grep -q '^# drift_deg_per_s = -1$' "$T_TMP/s" && grep -q 'slope: knee t_k = ' "$T_TMP/s"
t_ok $? "slope: drift and knee in the header"
awk '!/^#/ && NF { d = $5 - 0.5; exit !($4 == "slope" && d < 1e-9 && d > -1e-9) }' "$T_TMP/s"
t_ok $? "slope: bracket = |drift| x block"

# a bracket that does not straddle: exit 3, both classifications named
t_run "bracket not straddling: exit 3" 3 "does not straddle the threshold" \
	"$C" --method bisect -p "$P/supercritical.par" $FAST --t-end 10 --lo-deg 12 --hi-deg 15
grep -q 'delta0 = 12 deg: capture' "$T_TMP/err" && grep -q 'delta0 = 15 deg: capture' "$T_TMP/err"
t_ok $? "the message gives both classifications"
t_run "slope without passage: exit 3" 3 "no passage by t = " \
	"$C" --method slope -p "$P/supercritical.par" $FAST --t-end 2
t_run "integrator failure: exit 3" 3 "failed at t = " \
	"$C" --method bisect $FAST --t-end 5 --max-steps 3

# a window longer than the horizon, or than the samples: refused, never a verdict on NaN
t_run "--window longer than --t-end: exit 2" 2 "--window 200 s is longer than the horizon --t-end 150 s" \
	"$C" --method bisect --window 200
t_run "slope: --window longer than the run: exit 2" 2 "longer than the run's horizon 2 s" \
	"$C" --method slope -p "$P/supercritical.par" --t-end 2 --window 5
t_run "--window longer than the samples: exit 2" 2 "the samples span 1 s, less than the running-mean window 1.04 s" \
	"$C" --method bisect -p "$P/supercritical.par" $FAST --t-end 1.05 --rate 1 --window 1.04
! grep -q nan "$T_TMP/err" "$T_TMP/out"
t_ok $? "...and no nan anywhere"

# command line: exit 2
t_run "--method is required" 2 "--method slope|bisect|orbit is required" "$C"
t_run "bad --method" 2 "--method rk4: use slope, bisect or orbit" "$C" --method rk4
t_run "bad --integrator" 2 "--integrator rk4" "$C" --method bisect --integrator rk4
t_run "bad --dg-multiples" 2 "--dg-multiples '1,x'" "$C" --method bisect --dg-multiples 1,x
t_run "non-positive Dg multiple" 2 "-1 is not positive" "$C" --method bisect --dg-multiples 1,-1
t_run "empty bracket" 2 "want 0 <= lo < hi < 90" "$C" --method bisect --lo-deg 5 --hi-deg 5
t_run "positive drift" 2 "--drift 1: must be negative" "$C" --method slope --drift 1
t_run "--bracket-from-orbit with slope" 2 "--bracket-from-orbit: for --method bisect or orbit, not slope" \
	"$C" --method slope --bracket-from-orbit
t_run "--guess-deg with --bracket-from-orbit" 2 "exclude each other" "$C" --method bisect --guess-deg 9 --bracket-from-orbit
t_run "--guess-deg outside the bracket" 2 "--guess-deg 20: outside the bracket [2, 15]" "$C" --method bisect --guess-deg 20
t_run "every error reported" 2 "--t-end 'abc'" "$C" --method bisect --t-end abc --tol-deg 0
grep -q -- "--tol-deg 0: must be positive" "$T_TMP/err"
t_ok $? "...including the second one"
t_run "unknown --set key" 2 "unknown parameter 'nope'" "$C" --method bisect --set nope=1
t_run "bad parameter file" 1 "cannot open parameter file" "$C" --method bisect -p "$T_TMP/none.par"
t_run "--help exits 0" 0 "" "$C" --help
grep -q '^usage: critical-angle' "$T_TMP/out"
t_ok $? "--help prints usage on stdout"
if [ -w /dev/full ]; then
	t_run "a write error (/dev/full) is an error" 4 "write error" \
		sh -c "'$C' --method bisect -p '$P/supercritical.par' $FAST --t-end 10 --tol-deg 6 > /dev/full"
fi

# scripts/sweep: the make jobs under GNU parallel, locally with -j2
if command -v parallel >/dev/null 2>&1; then
	CRIT_FLAGS="$FAST --t-end 10 --tol-deg 3" BIN="$DL_BIN" "$DL_TOP/scripts/sweep" -j2 -o "$T_TMP/sw" \
		--sets supercritical --methods bisect --dg "1 2" --table "$T_TMP/sw/table.txt" >"$T_TMP/out" 2>"$T_TMP/err"
	t_ok $? "sweep -j2: two jobs under GNU parallel"
	[ -s "$T_TMP/sw/supercritical-dg1-bisect.txt" ] && [ -s "$T_TMP/sw/supercritical-dg2-bisect.txt" ]
	t_ok $? "sweep: one table per job, named as make names them"
	awk -F'\t' 'NR > 1 { n++; if ($7 != 0) bad = 1 } END { exit bad || n != 2 }' "$T_TMP/sw/sweep.log"
	t_ok $? "sweep: the job log shows two jobs, both exit 0"
	[ "$(grep -c '^supercritical [12] ' "$T_TMP/sw/table.txt")" -eq 2 ] &&
		grep -q '^# seed layout' "$T_TMP/sw/table.txt"
	t_ok $? "sweep: assembled table, long rows and the seed's layout"
	# the same job through make's entry point gives the same row
	BIN="$DL_BIN" CRIT_FLAGS="$FAST --t-end 10 --tol-deg 3" "$DL_TOP/scripts/sweep" --run-case "$T_TMP/one/supercritical-dg1-bisect.txt"
	a=$(grep -v '^#' "$T_TMP/one/supercritical-dg1-bisect.txt" | cut -d' ' -f1-10)
	b=$(grep -v '^#' "$T_TMP/sw/supercritical-dg1-bisect.txt" | cut -d' ' -f1-10)
	[ -n "$a" ] && [ "$a" = "$b" ]
	t_ok $? "sweep --run-case (make's job) reproduces the parallel job's row"
	t_run "sweep: a bad job name" 2 "want SET-dgK-METHOD.txt" "$DL_TOP/scripts/sweep" --run-case "$T_TMP/x.txt"
	printf ':\n' >"$T_TMP/hosts"
	BIN="$DL_BIN" "$DL_TOP/scripts/sweep" --dry-run --sshloginfile "$T_TMP/hosts" >"$T_TMP/out"
	[ "$(wc -l <"$T_TMP/out")" -eq 18 ]
	t_ok $? "sweep --dry-run: the 18 jobs of Table 3.2 (2 sets x 3 Dg x 3 methods)"
else
	echo "# skip: GNU parallel not installed, sweep not tested"
fi

# --for voltage and torque (lib/critical.h section 6): subcritical 25 deg,
# whose passage voltage (37 V at 250 s) a 5 s horizon already shows: a
# passage under the motor comes within 2 s, a capture runs the 5 s.
S25="-p $P/subcritical.par --set delta0_deg=25 --rtol 1e-7 --atol 1e-10 --t-end 5"
"$C" --method bisect --for delta0 -p "$P/supercritical.par" $FAST --t-end 10 --tol-deg 3 --dg-multiples 1,2 >"$T_TMP/b3"
cmp -s "$T_TMP/b" "$T_TMP/b3"
t_ok $? "--for delta0 is the default: the same bytes"
"$C" --method bisect --for voltage $S25 --lo 30 --hi 45 --tol 4 >"$T_TMP/v" 2>"$T_TMP/err"
t_ok $? "bisect --for voltage runs (drive dc implied)"
grep -q '^# columns: case Dg_multiple V_crit\[V\] method bracket\[V\] lo\[V\] hi\[V\] t_horizon\[s\] omega_r\[rad/s\] runs V_line\[V\] dV\[V\]$' "$T_TMP/v"
t_ok $? "--for voltage: the columns V_crit lo hi in volts"
grep -q '^# drive = dc$' "$T_TMP/v" && grep -q '^# voltage = not fixed: the quantity sought' "$T_TMP/v" &&
	grep -q '^# lo_V = 30$' "$T_TMP/v" && grep -q '^# motor_kt = 22.7$' "$T_TMP/v" && grep -q '^# margin = 0.15$' "$T_TMP/v"
t_ok $? "--for voltage: the motor in the header, the voltage sought, the bracket in volts, margin 0.15"
awk '!/^#/ && NF { n++; if ($1 != "subcritical" || $4 != "bisect" || !($6 < $3 && $3 < $7) || $5 > 4 || $8 != 5) bad = 1
	if ($11 != "nan" || $12 != "nan") bad = 1 }
	/bisect: lo .* V: capture \(.*\); hi .* V passes at t = / { note = 1 }
	END { exit bad || n != 1 || !note }' "$T_TMP/v"
t_ok $? "--for voltage: V_crit inside [lo, hi] <= tol, lo captured and hi passing, no V_line on a bisect row"
"$C" --method orbit --for torque $S25 >"$T_TMP/tq" 2>"$T_TMP/err"
t_ok $? "orbit --for torque runs"
grep -q '^# columns: case Dg_multiple T_crit\[N\*m\] method bracket\[N\*m\] lo\[N\*m\] hi\[N\*m\] t_horizon\[s\] omega_r\[rad/s\] runs$' "$T_TMP/tq" &&
	grep -q '^# torque = not fixed: the quantity sought T0' "$T_TMP/tq"
t_ok $? "--for torque: the columns T_crit lo hi in N m, the torque sought"
awk '!/^#/ && NF { n++; if ($4 != "orbit" || $3 != $6 || $3 != $7 || $5 != 0 || !($3 > 31.168)) bad = 1 }
	/T_crit = peak \+ T_Lc = / { note = 1 } END { exit bad || n != 1 || !note }' "$T_TMP/tq"
t_ok $? "--for torque, orbit: lo = hi = T_crit, above the seed's 31.168 N m at 25 deg"
# the torque bisection brackets what the orbit found: a spin-up under a
# constant torque passes within 5 s when T0 is 10 % above the peak, and is
# held below 1.05 Omega_r 10 % under it
Tc=$(awk '!/^#/ && NF { print $3 }' "$T_TMP/tq")
lo=$(awk -v t="$Tc" 'BEGIN { print 0.9 * t }') hi=$(awk -v t="$Tc" 'BEGIN { print 1.1 * t }')
"$C" --method bisect --for torque $S25 --lo "$lo" --hi "$hi" --tol 100 >"$T_TMP/tb" 2>"$T_TMP/err"
t_ok $? "bisect --for torque from 0.9 to 1.1 T_crit (orbit) straddles"

t_run "--for voltage with --method slope: exit 2" 2 "--for voltage: the slope method finds delta0 only" \
	"$C" --method slope --for voltage -p "$P/subcritical.par"
t_run "--voltage with --for voltage: exit 2" 2 "--voltage: --for voltage finds the voltage" \
	"$C" --method bisect --for voltage --voltage 30 -p "$P/subcritical.par"
t_run "unknown --for: exit 2" 2 "--for volts: use delta0, voltage or torque" \
	"$C" --method bisect --for volts -p "$P/subcritical.par"
t_run "--torque with --for torque: exit 2" 2 "--torque: --for torque finds the drive torque" \
	"$C" --method orbit --for torque --torque 40 -p "$P/subcritical.par"
t_run "--lo-deg with --for voltage: exit 2" 2 "--lo-deg goes with --for delta0, not --for voltage (use --lo)" \
	"$C" --method bisect --for voltage --lo-deg 3 -p "$P/subcritical.par"
t_run "--hi with --for delta0: exit 2" 2 "--hi goes with --for voltage or torque, not --for delta0 (use --hi-deg)" \
	"$C" --method bisect --hi 3 -p "$P/subcritical.par"
t_run "--for voltage with --drive pid: exit 2" 2 "--drive pid: --for voltage drives the DC motor" \
	"$C" --method bisect --for voltage --drive pid -p "$P/subcritical.par"
t_run "orbit --for voltage with a start: exit 2" 2 "--method orbit finds V_crit or T_crit without a bisection" \
	"$C" --method orbit --for voltage --guess 30 -p "$P/subcritical.par"

# a bisect job next to its orbit job's table starts from that table's
# answer (--guess-deg) and ends in the full bisection's leaf in fewer runs;
# the orbit table here is made up (one row, delta0_crit_deg the full one's)
NB="$FAST --t-end 10 --tol-deg 0.5"
job=supercritical-dg1-bisect.txt
BIN="$DL_BIN" CRIT_FLAGS="$NB" "$DL_TOP/scripts/sweep" --run-case "$T_TMP/full/$job" 2>"$T_TMP/err"
t_ok $? "sweep --run-case: a bisect job without an orbit table (full bracket)"
full=$(grep -v '^#' "$T_TMP/full/$job" | cut -d' ' -f1-9)
mkdir -p "$T_TMP/near"
printf '# columns: case Dg_multiple delta0_crit_deg method\nsupercritical 1 %s orbit\n' "$(t_col "$T_TMP/full/$job" delta0_crit_deg)" \
	>"$T_TMP/near/supercritical-dg1-orbit.txt"
BIN="$DL_BIN" CRIT_FLAGS="$NB" "$DL_TOP/scripts/sweep" --run-case "$T_TMP/near/$job" 2>"$T_TMP/err"
t_ok $? "a bisect job next to its orbit job's table"
[ -n "$full" ] && [ "$(grep -v '^#' "$T_TMP/near/$job" | cut -d' ' -f1-9)" = "$full" ] &&
	grep -q '^# start = leaves around --guess-deg ' "$T_TMP/near/$job"
t_ok $? "...starts from its answer: the same row as the full bisection ($full)"
[ "$(t_col "$T_TMP/near/$job" runs)" -lt "$(t_col "$T_TMP/full/$job" runs)" ]
t_ok $? "...in fewer runs ($(t_col "$T_TMP/near/$job" runs) against $(t_col "$T_TMP/full/$job" runs))"

# the figure script draws the assembled table
if command -v gnuplot >/dev/null 2>&1 && [ -s "$T_TMP/sw/table.txt" ]; then
	gnuplot -e "in='$T_TMP/sw/table.txt'; out='$T_TMP/fig.png'" "$DL_TOP/plots/critical.gp" 2>"$T_TMP/err" &&
		[ -s "$T_TMP/fig.png" ]
	t_ok $? "plots/critical.gp smoke run"
fi
t_done
