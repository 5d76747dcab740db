#!/bin/sh
# The sliding-mode chain: linearize --drive (the input matrix B),
# fourier-approx carrying it, smc-design, simulate --drive smc|smc-dc, and
# their refusals.
. "$(dirname "$0")/lib.sh"
B="$DL_BIN"
P="$DL_TOP/datasets/params/supercritical.par"
meta() { sed -n "s/^# $2 = //p" "$1" | head -1; }
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b; exit !(d <= t * (s > 1 ? s : 1)) }'; }

# ---- the input matrix in the LTV stream ----
"$B/linearize" -p "$P" --omega 300 --samples 16 >"$T_TMP/n.ltv"
"$B/linearize" -p "$P" --omega 300 --samples 16 --drive torque >"$T_TMP/t.ltv"
"$B/linearize" -p "$P" --omega 300 --samples 16 --drive dc >"$T_TMP/d.ltv"
t_ok $? "linearize --drive torque and --drive dc"
! grep -q 'B_1_1' "$T_TMP/n.ltv" && grep -q '^# columns: .* f_3\[N.m\] B_1_1\[1\] B_2_1\[1\] B_3_1\[1\]$' "$T_TMP/t.ltv"
t_ok $? "no --drive: no B; torque: columns B_1_1 B_2_1 B_3_1 after f"
[ "$(t_col "$T_TMP/t.ltv" B_1_1 | sort -u)" = 1 ] && [ "$(t_col "$T_TMP/t.ltv" B_2_1 | sort -u)" = 0 ]
t_ok $? "torque: B = e_phi in every sample"
kt=22.7 kb=0.0227 ra=0.87
near "$(t_col "$T_TMP/d.ltv" B_1_1 | sort -u)" "$(echo "$kt / $ra" | bc -l)" 1e-15
t_ok $? "dc: B_11 = k_t / R_a (eq. 7.17)"
paste "$T_TMP/n.ltv" "$T_TMP/d.ltv" >/dev/null
c0=$(t_col "$T_TMP/n.ltv" C_1_1 | head -1) c1=$(t_col "$T_TMP/d.ltv" C_1_1 | head -1)
near "$(echo "$c1 - $c0" | bc -l)" "$(echo "$kt * $kb / $ra" | bc -l)" 1e-12
t_ok $? "dc: C_11 gains k_t k_b / R_a (eq. 7.19)"
[ "$(t_col "$T_TMP/n.ltv" K_2_3)" = "$(t_col "$T_TMP/d.ltv" K_2_3)" ]
t_ok $? "dc: K unchanged"
near "$(meta "$T_TMP/d.ltv" input_ref)" "$(echo "$ra * ($(meta "$T_TMP/d.ltv" torque) + $kt * $kb / $ra * 300) / $kt" | bc -l)" 1e-12
t_ok $? "dc: the reference voltage V0 = R_a (Tm + c_m Omega) / k_t in the header"
"$B/fourier-approx" -n 4 "$T_TMP/t.ltv" >"$T_TMP/t.f"
grep -q ' Bc_1_1\[1\] Bc_2_1\[1\] Bc_3_1\[1\] Bs_1_1\[1\]' "$T_TMP/t.f" && [ "$(meta "$T_TMP/t.f" recon_rel_B)" = 0 ]
t_ok $? "fourier-approx carries B (Bc, Bs), its truncation exact"
"$B/floquet" "$T_TMP/n.ltv" | grep -v '^# \(in\.\|tool\|version\|time\)' >"$T_TMP/fn"
"$B/floquet" "$T_TMP/t.ltv" | grep -v '^# \(in\.\|tool\|version\|time\)' >"$T_TMP/ft"
cmp -s "$T_TMP/fn" "$T_TMP/ft"
t_ok $? "floquet ignores B: the same multipliers with and without"
t_run "--drive pid is not an input of the periodic model" 2 "--drive pid: want torque or dc" "$B/linearize" -p "$P" --omega 300 --drive pid
t_run "--drive dc about the orbit: refused" 2 "steady spin only" "$B/linearize" -p "$P" --omega 300 --drive dc --about orbit
t_run "--drive dc with an armature inductance: refused" 2 "the periodic model takes the quasi-static motor" \
	"$B/linearize" -p "$P" --omega 300 --drive dc --set motor_La=0.01

# ---- smc-design ----
"$B/smc-design" --omega-range 100:200 --omega-points 3 "$T_TMP/t.f" >"$T_TMP/des" 2>"$T_TMP/err"
t_ok $? "smc-design on the Fourier stream, three design speeds"
[ "$(meta "$T_TMP/des" design)" = smc ] && [ "$(meta "$T_TMP/des" nstate)" = 6 ] && [ "$(grep -c '^[0-9]' "$T_TMP/des")" = 3 ]
t_ok $? "design stream: design = smc, 6 states, one row per design speed"
[ "$(meta "$T_TMP/des" smc.S | wc -w)" = 6 ] && [ "$(meta "$T_TMP/des" smc.poles | wc -w)" = 10 ] \
	&& [ "$(meta "$T_TMP/des" smc.T | wc -w)" = 36 ]
t_ok $? "S (1 x 6), the 5 reduced poles (re, im), T (6 x 6)"
near "$(meta "$T_TMP/des" smc.sb_err)" 0 1e-14 && near "$(meta "$T_TMP/des" smc.tb_err)" 0 1e-14
t_ok $? "S B_N = 1 and T B_N = [0; B2] to rounding"
awk '/^# smc.poles = / { for (i = 4; i <= NF; i += 2) if ($i >= 0) bad = 1 } END { exit bad }' "$T_TMP/des"
t_ok $? "the reduced closed loop is Hurwitz"
grep -q '^# output.status = fails$' "$T_TMP/des" && grep -q 'output feedback: the full-state surface S is not of the form G C' "$T_TMP/err"
t_ok $? "the seed's sensors: the output-surface check fails, said in the stream and on stderr"
grep -q '^# output.check = .*invariant zeros are stable' "$T_TMP/des"
t_ok $? "... with rank C B_N and the invariant zeros checked"
"$B/smc-design" --outputs phi,delta,twist,dphi,ddelta,dtwist "$T_TMP/t.f" >"$T_TMP/desf" 2>/dev/null
[ "$(meta "$T_TMP/desf" output.status)" = ok ]
t_ok $? "every state measured: the output surface is S itself"
# a speed other than the stream's is linearised again from the header's model: at 300 (1 + 1e-11)
# rad/s it must give the stream's own numbers (to the truncation at order 4: 1e-6)
"$B/smc-design" --omega-range 300:300 --omega-points 1 "$T_TMP/t.f" >"$T_TMP/d300" 2>/dev/null
"$B/smc-design" --omega-range 300.000000003:300.000000003 --omega-points 1 "$T_TMP/t.f" >"$T_TMP/d301" 2>/dev/null
a=$(grep '^[0-9]' "$T_TMP/d300" | cut -d' ' -f3) b=$(grep '^[0-9]' "$T_TMP/d301" | cut -d' ' -f3)
[ -n "$a" ] && near "$b" "$a" 1e-6 && [ "$a" != "$b" ]
t_ok $? "another design speed: relinearised from the header (alpha2 $a vs $b)"
t_run "no input in the stream" 1 "no input (no columns B_i_j)" "$B/smc-design" "$T_TMP/n.ltv"
t_run "bad --omega-range" 2 "--omega-range '3': want LO:HI" "$B/smc-design" --omega-range 3 "$T_TMP/t.f"
t_run "--omega-range with LO > HI" 2 "--omega-range '300:100': want LO:HI with 0 < LO <= HI" "$B/smc-design" --omega-range 300:100 "$T_TMP/t.f"
t_run "--q with an empty item" 2 "--q '1,,2': want 1 to 16 numbers >= 0" "$B/smc-design" --q 1,,2 "$T_TMP/t.f"
t_run "--r negative" 2 "--r '-1': want 1 to 16 numbers >= 0" "$B/smc-design" --r -1 "$T_TMP/t.f"
t_run "--q of the wrong length" 2 "--q has 2 values" "$B/smc-design" --q 1,2 "$T_TMP/t.f"
# weights on the full state (lib/smc.h dl_smc_design_state)
"$B/smc-design" "$T_TMP/t.f" 2>/dev/null | grep '^# smc.S = ' >"$T_TMP/s_q"
"$B/smc-design" --q-state 1 "$T_TMP/t.f" 2>/dev/null >"$T_TMP/dqx"
grep '^# smc.S = ' "$T_TMP/dqx" | awk -v f="$T_TMP/s_q" 'BEGIN { getline l < f; n = split(l, a) }
	{ for (i = 4; i <= NF; i++) { d = $i - a[i]; if (d < 0) d = -d; s = a[i] < 0 ? -a[i] : a[i]; if (s > m) m = s; if (d > e) e = d } }
	END { exit !(n > 4 && e <= 1e-12 * m) }' && grep -q '^# smc.Qx_diag = 1 1 1 1 1 1$' "$T_TMP/dqx" && ! grep -q '^# smc.Q_diag' "$T_TMP/dqx"
t_ok $? "--q-state 1: the surface of Q = I, R = 1 (T orthogonal), Qx_diag in the stream"
t_run "--q-state with --q" 2 "--q-state weighs the full state: it excludes --q and --r" "$B/smc-design" --q-state 1 --q 2 "$T_TMP/t.f"
t_run "--q-state of the wrong length" 2 "--q-state has 4 values: want 1 or 6" "$B/smc-design" --q-state 1,1,1,1 "$T_TMP/t.f"
t_run "--q-state on the angles only" 1 "Q22 = T2 Q_x T2' is singular" "$B/smc-design" --q-state 1,1,1,0,0,0 "$T_TMP/t.f"
# the voltage design at 35 deg supercritical: with Q = I slowly unstable at
# 320-420 rad/s (docs/smc.md); a weight of 10 on the input angle's deviation
# makes it Floquet-stable at every design speed, at the same switching gain
"$B/linearize" -p "$P" --set delta0_deg=35 --omega 300 --drive dc | "$B/fourier-approx" -n 16 >"$T_TMP/dc35.f"
"$B/smc-design" --q-state 10,1,1,1,1,1 --omega-range 20:420 --omega-points 5 "$T_TMP/dc35.f" 2>/dev/null >"$T_TMP/d35"
awk '/^# closed_loop.stable = / { st = $4 } !/^#/ && NF { n++; if ($8 > m) m = $8 } END { exit !(st == "yes" && n == 5 && m < 0.99) }' "$T_TMP/d35"
t_ok $? "dc, 35 deg: --q-state 10,1,1,1,1,1 Floquet-stable at 20..420 rad/s (max |mu| < 0.99)"
# the surface designed on the seed's sensors (phi, dphi, delta, ddelta)
"$B/smc-design" --surface output --omega-range 20:420 --omega-points 5 "$T_TMP/dc35.f" >"$T_TMP/dout" 2>"$T_TMP/dout.err"
t_ok $? "--surface output on the 35-degree voltage design"
awk '/^# smc.S = / { ok = ($6 == 0 && $9 == 0 && $4 != 0 && $5 != 0 && $7 != 0 && $8 != 0) }
	/^# output.status = / { st = $4 } /^# closed_loop.stable = / { cl = $4 } /^# output.G = / { ng = NF - 3 }
	END { exit !(ok && st == "ok" && cl == "yes" && ng == 4) }' "$T_TMP/dout" && [ ! -s "$T_TMP/dout.err" ]
t_ok $? "output surface: no twist columns in S, G of 4 sensors, Floquet-stable at every design speed (the full-state one is not), stderr silent"
"$B/simulate" -p "$P" --set delta0_deg=35 --drive smc-dc --design "$T_TMP/dout" --set Vmax=320 --method cvode-bdf \
	--ref-start 200 --t-end 2 --rate 10 --rtol 1e-7 >"$T_TMP/sout" 2>"$T_TMP/err"
t_ok $? "simulate --drive smc-dc with the output surface"
t_run "--surface output without usable outputs" 1 "no surface on the outputs" "$B/smc-design" --surface output --outputs dphi "$T_TMP/t.f"
t_run "--surface other" 2 "--surface other: want state or output" "$B/smc-design" --surface other "$T_TMP/t.f"
t_run "an output that is not a state" 2 "'speed' is not a state" "$B/smc-design" --outputs phi,speed "$T_TMP/t.f"

# ---- simulate --drive smc ----
"$B/linearize" -p "$P" --omega 300 --drive torque | "$B/fourier-approx" -n 8 | "$B/smc-design" >"$T_TMP/design.txt" 2>/dev/null
"$B/simulate" -p "$P" --drive smc --design "$T_TMP/design.txt" --t-end 3 --rate 20 >"$T_TMP/run" 2>"$T_TMP/err"
t_ok $? "linearize | fourier-approx | smc-design > design.txt; simulate --drive smc --design design.txt"
grep -q '^# columns: .* Pmech\[W\] s\[N\*m\*s\] eta\[N\*m\]$' "$T_TMP/run"
t_ok $? "smc: columns s and eta after the drive's"
awk '/^# columns:/ { for (i = 3; i <= NF; i++) { c = $i; sub(/\[.*/, "", c); k[c] = i - 2 } }
     !/^#/ { e = $k["err"]; if (e < 0) e = -e; if (e > m) m = e } END { exit !(m < 0.05) }' "$T_TMP/run"
t_ok $? "smc tracks the ramp: |Omega_ref - dphi| < 0.05 rad/s over 3 s"
# s in the output is S x of the output's own columns: x = (phi - t^2, delta - delta0, twist - twist0,
# dphi - 2 t, ddelta, dtwist) on the 2 rad/s^2 ramp (twist0 = 0 here): the law sees the full state
awk -v S="$(meta "$T_TMP/design.txt" smc.S)" 'BEGIN { split(S, w, " ") }
     /^# delta0_deg = / { d0 = $4 * atan2(0, -1) / 180 }
     /^# columns:/ { for (i = 3; i <= NF; i++) { c = $i; sub(/\[.*/, "", c); k[c] = i - 2 } }
     !/^#/ && NF { t = $1; x[1] = $k["phi"] - t * t; x[2] = $k["delta"] - d0; x[3] = $k["twist"]
       x[4] = $k["dphi"] - 2 * t; x[5] = $k["ddelta"]; x[6] = $k["dtwist"]
       s = 0; for (j = 1; j <= 6; j++) s += w[j] * x[j]
       d = s - $k["s"]; if (d < 0) d = -d; sc = $k["s"] < 0 ? -$k["s"] : $k["s"]; if (d > 1e-9 * (sc > 1e-3 ? sc : 1e-3)) bad = 1; n++ }
     END { exit bad || !n }' "$T_TMP/run"
t_ok $? "smc: the column s is S x of the run's own state (the law sees delta and the twist)"
"$B/simulate" -p "$P" --drive pid --t-end 0.1 --rate 100 | grep '^# columns:' >"$T_TMP/cp"
! grep -q ' s\[' "$T_TMP/cp" && [ "$(wc -w <"$T_TMP/cp")" = 28 ]
t_ok $? "other drives: no s, eta columns (26 columns as before)"
"$B/linearize" -p "$P" --omega 300 --drive dc --samples 16 | "$B/smc-design" >"$T_TMP/ddc.txt" 2>/dev/null
"$B/simulate" -p "$P" --drive smc-dc --design "$T_TMP/ddc.txt" --set Vmax=30 --t-end 2 --rate 20 >"$T_TMP/rdc"
t_ok $? "smc-dc with its voltage design"
awk '/^# columns:/ { for (i = 3; i <= NF; i++) if ($i ~ /^Va\[/) k = i - 2 } !/^#/ { if ($k > 30 || $k < -30) bad = 1 } END { exit bad }' "$T_TMP/rdc"
t_ok $? "smc-dc: |Va| <= Vmax"
t_run "a design for another parameter" 1 "designed for delta0_deg = 15, this run has 20" \
	"$B/simulate" -p "$P" --set delta0_deg=20 --drive smc --design "$T_TMP/design.txt" --t-end 0.1
t_run "a design for another model" 1 "for 3 dofs (model 3dof), this run's model has 2" \
	"$B/simulate" --model 2dof -p "$P" --drive smc --design "$T_TMP/design.txt" --t-end 0.1
t_run "a torque design on smc-dc" 1 "designed for the input of drive 'torque'" \
	"$B/simulate" -p "$P" --drive smc-dc --design "$T_TMP/design.txt" --t-end 0.1
t_run "a voltage design for another motor" 1 "designed for motor_Ra = 0.87, this run has 1" \
	"$B/simulate" -p "$P" --drive smc-dc --set motor_Ra=1 --design "$T_TMP/ddc.txt" --t-end 0.1
sed 's/^# nstate = 6$/# nstate = 5/' "$T_TMP/design.txt" >"$T_TMP/bad.txt"
t_run "a design of the wrong size" 1 "nstate = 5" "$B/simulate" -p "$P" --drive smc --design "$T_TMP/bad.txt" --t-end 0.1
sed '/^# smc.S = /d' "$T_TMP/design.txt" >"$T_TMP/bad2.txt"
t_run "a design without S" 1 "no header key smc.S" "$B/simulate" -p "$P" --drive smc --design "$T_TMP/bad2.txt" --t-end 0.1
t_run "an LTV stream as a design" 1 "not a design stream" "$B/simulate" -p "$P" --drive smc --design "$T_TMP/t.ltv" --t-end 0.1
t_run "--drive smc without --design" 2 "--drive smc needs --design FILE" "$B/simulate" --drive smc
t_run "--design with --drive pid" 2 "--design goes with --drive smc or smc-dc" "$B/simulate" --drive pid --design "$T_TMP/design.txt"
t_done
