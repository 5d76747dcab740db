#!/bin/sh
# The drive experiments' chain (mk/drives.mk): scripts/drive-case decodes a
# run name into simulate, scripts/drive-table classifies and integrates,
# plots/drivetime.gp and plots/voltcmp.gp draw.  Oracles:
# - synthetic streams at a constant output speed w: the final mean speed is
#   w, the verdict follows from w against w_eq and Omega_r, the energy of a
#   constant power P over t_end is P t_end, the balance ratio is
#   Pmech / (Pel - Pcu) of the columns;
# - Omega_r = w_t / 2 of the header's Js, JL, kt (closed form);
# - a real dc spin-up at delta0 = 1 deg, 3 V, 40 s: the rigid line's closed
#   form w_eq = kt V / (kt kb + Ra Dg) within 0.1 % (the misalignment's
#   ripple at 1 deg and the remaining transient, e^(-35/4), are far below),
#   and the Table 7.1 motor's power ratio kt/kb = 1000;
# - the PID II gain rule Kp2 = eps kL L^2, Kd2 = eps xi kL L^2 in the header.
. "$(dirname "$0")/lib.sh"
C="$DL_TOP/scripts/drive-case"
D="$DL_TOP/scripts/drive-table"
cd "$DL_TOP" || exit 1

# synth NAME W V PIN: a dc run at constant output speed W [rad/s] under V
# volts, Pin = PIN W, Pel 2, Pcu 0.5, Pmech 1500 (ratio 1000), 20 s at 100 Hz
synth() {
	awk -v w="$2" -v v="$3" -v P="$4" 'BEGIN {
		print "# tool = test"; print "# drive = dc"; printf "# voltage = %s\n", v; print "# delta0_deg = 1"
		print "# Dg = 0.0181"; print "# motor_kt = 22.7"; print "# motor_kb = 0.0227"; print "# motor_Ra = 0.87"
		print "# motor_J = 0"; print "# motor_b = 0"; print "# Vmax = 48"
		print "# derived: m = 1 kg, mL = 1 kg, Js = 0.5 kg m^2, JL = 1 kg m^2, Is = 1 kg m^2"
		print "# derived.kt = 100000"; print "# t_end = 20"
		print "# columns: t[s] phi[rad] twist[rad] thetaL[rad] deltah[rad] Pin[W] err[rad/s] Pel[W] Pcu[W] Pmech[W]"
		for (i = 0; i <= 2000; i++) { t = i / 100
			printf "%.17g %.17g 0 %.17g 0 %s %s 2 0.5 1500\n", t, w * t, w * t, P, -w }
	}' >"$T_TMP/$1.txt"
}
# w_t^2 = 1e5 (1/(2 * 0.5) + 1/1.5) = 166666.67, Omega_r = 204.124 rad/s;
# w_eq(V) = 22.7 V / (22.7 * 0.0227 + 0.87 * 0.0181) = 42.746 V rad/s
synth pl 85.0 2 100     # w_eq(2) = 85.49: 0.6 % below, < Omega_r
synth cap 100.0 3 100   # w_eq(3) = 128.2: 22 % below
synth pass 400.0 10 100 # above Omega_r
"$D" "$T_TMP/pl.txt" "$T_TMP/cap.txt" "$T_TMP/pass.txt" >"$T_TMP/tab" 2>"$T_TMP/err"
t_ok $? "drive-table on three synthetic runs"
row() { awk -v r="$1" -v c="$2" '$1 == r { print $c; exit }' "$T_TMP/tab"; }
[ "$(row pl 8) $(row cap 8) $(row pass 8)" = "power-limited captured passed" ]
t_ok $? "verdicts power-limited, captured, passed (got $(row pl 8) $(row cap 8) $(row pass 8))"
awk -v o="$(row pl 5)" -v f="$(row cap 7)" -v q="$(row pl 6)" 'BEGIN {
	x = sqrt(1e5 * (1 + 1 / 1.5)) / 2; y = 22.7 * 2 / (22.7 * 0.0227 + 0.87 * 0.0181)
	exit !((o - x) ^ 2 < (1e-4 * x) ^ 2 && (f - 100) ^ 2 < 1e-8 && (q - y) ^ 2 < (1e-4 * y) ^ 2) }'
t_ok $? "Omega_r $(row pl 5) = w_t/2 of the header, w_eq $(row pl 6) closed form, final $(row cap 7) = w"
awk -v e="$(row pl 13)" -v l="$(row pl 14)" 'BEGIN { exit !((e - 2) ^ 2 < 1e-12 && (l - 0.04) ^ 2 < 1e-12) }'
t_ok $? "E_in $(row pl 13) kJ = 100 W x 20 s, E_el $(row pl 14) kJ = 2 W x 20 s"
[ "$(row pl 9) $(row pl 11)" = "- -" ]
t_ok $? "no speed error without a controller, no peaks away from the resonance"
r=$(awk '/^# columns: run V/ { s = 1; next } s && $1 == "cap" { print $7 }' "$T_TMP/tab")
[ "$r" = 1000 ]
t_ok $? "power balance Pmech/(Pel - Pcu) = 1500/1.5 = $r"
"$D" -r "$T_TMP/pass.txt" >"$T_TMP/res"
awk -v o="$(cat "$T_TMP/res")" 'BEGIN { x = sqrt(1e5 * (1 + 1 / 1.5)) / 2; exit !((o - x) ^ 2 < (1e-9 * x) ^ 2) }'
t_ok $? "drive-table -r prints Omega_r alone ($(cat "$T_TMP/res"))"

# a real constant-voltage spin-up through drive-case
mkdir -p "$T_TMP/run"
T_END=40 BIN="$DL_BIN" "$C" "$T_TMP/run/dc-sub-d1-v3.txt" 2>"$T_TMP/err"
t_ok $? "drive-case dc-sub-d1-v3 runs simulate"
"$D" "$T_TMP/run/dc-sub-d1-v3.txt" >"$T_TMP/tab" 2>"$T_TMP/err"
t_ok $? "drive-table on it"
f=$(row dc-sub-d1-v3 7)
awk -v f="$f" 'BEGIN { y = 22.7 * 3 / (22.7 * 0.0227 + 0.87 * 0.0181); exit !((f - y) ^ 2 < (1e-3 * y) ^ 2) }'
t_ok $? "final speed $f = w_eq = kt V/(kt kb + Ra Dg) = 128.24 within 0.1 %; verdict $(row dc-sub-d1-v3 8)"
r=$(awk '/^# columns: run V/ { s = 1; next } s && NF { print $7 }' "$T_TMP/tab")
awk -v r="$r" 'BEGIN { exit !((r - 1000) ^ 2 < 1e-6) }'
t_ok $? "Table 7.1 motor: Pmech/(Pel - Pcu) = kt/kb = 1000 (got $r)"

# the PID II rule
T_END=0.5 BIN="$DL_BIN" "$C" "$T_TMP/run/pid2-super-d35-e0.5.txt" 2>"$T_TMP/err"
t_ok $? "drive-case pid2-super-d35-e0.5"
k=$(sed -n 's/^# Kp2 = //p' "$T_TMP/run/pid2-super-d35-e0.5.txt" | tail -n 1)
d=$(sed -n 's/^# Kd2 = //p' "$T_TMP/run/pid2-super-d35-e0.5.txt" | tail -n 1)
awk -v k="$k" -v d="$d" 'BEGIN { L2 = 3.335 ^ 2; exit !((k - 0.5 * 1e7 * L2) ^ 2 < (1e-12 * k) ^ 2 && (d - 0.5 * 2e-4 * 1e7 * L2) ^ 2 < (1e-12 * d) ^ 2) }'
t_ok $? "PID II gains Kp2 = $k = 0.5 kL L^2, Kd2 = $d = 0.5 xi kL L^2"

t_run "drive-case: unknown drive" 2 "unknown drive 'pdi'" "$C" "$T_TMP/run/pdi-super-d15.txt"
t_run "drive-case: dc without -v" 2 "needs -v" "$C" "$T_TMP/run/dc-super-d15.txt"
t_run "drive-case: unknown case" 2 "neither super nor sub" "$C" "$T_TMP/run/dc-mid-d15-v3.txt"

# the plots (smoke runs)
if command -v gnuplot >/dev/null 2>&1; then
	T_END=2 BIN="$DL_BIN" "$C" "$T_TMP/run/piddc-super-d15.txt" 2>"$T_TMP/err" &&
	gnuplot -e "in='$T_TMP/run/piddc-super-d15.txt'; out='$T_TMP/t.png'; motor=1; res=400.9" plots/drivetime.gp 2>"$T_TMP/err" &&
	[ -s "$T_TMP/t.png" ]
	t_ok $? "drivetime.gp draws a pid-dc run"
	"$D" "$T_TMP/run/dc-sub-d1-v3.txt" >"$T_TMP/tab.txt" &&
	gnuplot -e "pre='$T_TMP/run/dc-sub-d1-v'; vs='3'; out='$T_TMP/v.png'; res=244; tab='$T_TMP/tab.txt'" plots/voltcmp.gp 2>"$T_TMP/err" &&
	gnuplot -e "pre='$T_TMP/run/dc-sub-d1-v'; vs='3'; out='$T_TMP/z.png'; res=244; zoom=1" plots/voltcmp.gp 2>>"$T_TMP/err" &&
	[ -s "$T_TMP/v.png" ] && [ -s "$T_TMP/z.png" ]
	t_ok $? "voltcmp.gp draws, with the table and zoomed"
fi
t_done
