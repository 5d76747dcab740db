#!/bin/sh
# bench/sim_bench.sh: simulate against the SciPy peer (bench/sim_peer.py),
# the integrators against each other at equal accuracy, and the 200 s
# spin-up against its right-hand-side floor.  All measured in this run.
# Environment: BIN (tools), FLOOR (rhs_floor binary), PY (/usr/bin/python3).
set -eu
BIN=${BIN:-build/bin}
FLOOR=${FLOOR:-build/bench/rhs_floor}
PY=${PY:-/usr/bin/python3}
here=$(dirname "$0")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
el() { echo "$2 - $1" | bc -l; }
mkdir -p out

echo "# 1. simulate vs SciPy solve_ivp: 3-DOF, supercritical, delta0 = 15 deg, 10 s spin-up,"
echo "#    rtol 1e-9, atol 1e-13 for both; ours: the whole run writing its 1 kHz text stream;"
echo "#    peer: the integration alone.  Agreement: max relative difference of dthetaL at t = 1..10 s."
t0=$(now); "$BIN/simulate" --set delta0_deg=15 --t-end 10 -o "$tmp/ours.txt"; t1=$(now)
ours=$(el "$t0" "$t1")
grep -v '^#' "$tmp/ours.txt" | awk 'NR > 1 && ($1 == int($1)) { print $9 }' > "$tmp/ours.speed"
echo "#    LSODA at rtol 1e-9 is less accurate than the rest (1e-8); at rtol 1e-11 it matches them."
printf '%-8s %8s %10s %10s %12s %10s\n' peer rtol peer_s ours_s ratio max_rel_diff
for mt in LSODA:1e-9:1e-13 LSODA:1e-11:1e-15 DOP853:1e-9:1e-13 RK45:1e-9:1e-13; do
	m=${mt%%:*} r=${mt#*:} a=${r#*:} r=${r%%:*}
	"$PY" "$here/sim_peer.py" $m $r $a 10 15 > "$tmp/peer"
	pw=$(head -n 1 "$tmp/peer" | cut -d' ' -f1)
	tail -n +2 "$tmp/peer" > "$tmp/peer.speed"
	d=$(paste "$tmp/ours.speed" "$tmp/peer.speed" | awk '{ r = ($1 - $2) / $2; if (r < 0) r = -r; if (r > m) m = r } END { printf "%.2g", m }')
	printf '%-8s %8s %10.3f %10.3f %11.1fx %10s\n' $m $r "$pw" "$ours" "$(echo "$pw / $ours" | bc -l)" "$d"
done

echo
echo "# 2. integrators at equal accuracy: 10 s spin-up, error = max |dthetaL - ref| / range"
echo "#    (ref: cvode-adams at rtol 1e-12, atol 1e-16), atol = 1e-4 rtol, output at 100 Hz"
"$BIN/simulate" --set delta0_deg=15 --t-end 10 --rate 100 --rtol 1e-12 --atol 1e-16 > "$tmp/ref.txt"
printf '%-12s %8s %10s %10s %10s\n' method rtol seconds rhs_evals error
for m in cvode-adams arkode-erk cvode-bdf; do
	for r in 1e-6 1e-8 1e-10; do
		a=$(echo "$r" | awk '{ printf "%g", $1 * 1e-4 }')
		t0=$(now)
		if "$BIN/simulate" --set delta0_deg=15 --t-end 10 --rate 100 --rtol $r --atol $a --method $m --stats \
			> "$tmp/m.txt" 2> "$tmp/st"; then
			t1=$(now)
			ev=$(sed -n 's/.* \([0-9]*\) rhs evaluations.*/\1/p' "$tmp/st")
			er=$(paste "$tmp/m.txt" "$tmp/ref.txt" | awk '!/^#/ { d = $9 - $27; if (d < 0) d = -d; if (d > e) e = d; if ($27 > hi) hi = $27 } END { printf "%.2g", e / hi }')
			printf '%-12s %8s %10.3f %10s %10s\n' $m $r "$(el "$t0" "$t1")" "$ev" "$er"
		else
			printf '%-12s %8s %10s %10s %10s\n' $m $r failed - "$(tail -n 1 "$tmp/st" | cut -c1-60)"
		fi
	done
done

echo
echo "# 3. 200 s 3-DOF spin-up at rtol 1e-8 (atol 1e-12) against its RHS floor"
echo "#    (each timing the best of 3 runs: the machine is shared)"
best() {  # best CMD...: smallest wall time of 3 runs, seconds
	b=
	for _ in 1 2 3; do
		t0=$(now); "$@"; t1=$(now)
		d=$(el "$t0" "$t1")
		if [ -z "$b" ] || [ "$(echo "$d < $b" | bc -l)" -eq 1 ]; then b=$d; fi
	done
	echo "$b"
}
ns=$(for _ in 1 2 3; do "$FLOOR" 3dof 3000000 2>/dev/null; done | sort -n | head -n 1)
w1=$(best sh -c "'$BIN/simulate' --set delta0_deg=15 --t-end 200 --rtol 1e-8 --atol 1e-12 --rate 1 --stats > /dev/null 2> '$tmp/st'")
wk=$(best "$BIN/simulate" --set delta0_deg=15 --t-end 200 --rtol 1e-8 --atol 1e-12 -o "$tmp/big.txt")
ev=$(sed -n 's/.* \([0-9]*\) rhs evaluations.*/\1/p' "$tmp/st")
st=$(sed -n 's/.*: \([0-9]*\) steps.*/\1/p' "$tmp/st")
floor=$(echo "$ev * $ns / 1000000000" | bc -l)
echo "rhs cost: $ns ns per evaluation (bench/rhs_floor)"
echo "steps: $st, rhs evaluations: $ev, per torsional period (127.6 Hz): $(echo "$ev / (200 * 127.6)" | bc -l | cut -c1-6)"
echo "RHS floor: $(printf '%.3f' "$floor") s"
echo "integration only (1 sample/s): $(printf '%.3f' "$w1") s = $(printf '%.2f' "$(echo "$w1 / $floor" | bc -l)") x floor"
echo "with the 1 kHz text stream:    $(printf '%.3f' "$wk") s = $(printf '%.2f' "$(echo "$wk / $floor" | bc -l)") x floor"
echo "wall time shares (1 kHz run): RHS $(printf '%.0f' "$(echo "100 * $floor / $wk" | bc -l)")%, integrator $(printf '%.0f' "$(echo "100 * ($w1 - $floor) / $wk" | bc -l)")%, output $(printf '%.0f' "$(echo "100 * ($wk - $w1) / $wk" | bc -l)")%"

echo
echo "# 4. at equal accuracy (issue 11): 20 s 3-DOF spin-up at 1 kHz, delta0 = 15 deg."
echo "#    error = max over the 20 001 samples of |dphi - ref| / max |ref|, ref = ours at"
echo "#    rtol 1e-13, atol 1e-17 (the peer's DOP853 at rtol 1e-12 checks that both codes"
echo "#    integrate the same model).  Peer: DOP853 at rtol 1e-8, atol 1e-12, its integration"
echo "#    alone (best of 2); ours: the whole process writing its 1 kHz stream (best of 3), at the"
echo "#    fastest of the settings below (atol = 1e-4 rtol) whose error is at most the peer's."
"$BIN/simulate" --set delta0_deg=15 --t-end 20 --rtol 1e-13 --atol 1e-17 > "$tmp/ref20.txt"
grep -v '^#' "$tmp/ref20.txt" | awk '{ print $3 }' > "$tmp/ref20.dphi"
err20() {  # err20 FILE: the relative error of a one-column dphi file against the reference
	paste "$1" "$tmp/ref20.dphi" | awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > e) e = d; a = $2 < 0 ? -$2 : $2; if (a > hi) hi = a }
		END { if (NR != 20001) { print "rows"; exit } printf "%.3g", e / hi }'
}
"$PY" "$here/sim_peer.py" DOP853 1e-12 1e-16 20 15 1000 | tail -n +2 > "$tmp/pt.dphi"
echo "peer DOP853 rtol 1e-12 against ref: $(err20 "$tmp/pt.dphi")"
pbest=
for _ in 1 2; do
	"$PY" "$here/sim_peer.py" DOP853 1e-8 1e-12 20 15 1000 > "$tmp/p20"
	pw=$(head -n 1 "$tmp/p20" | cut -d' ' -f1)
	if [ -z "$pbest" ] || [ "$(echo "$pw < $pbest" | bc -l)" -eq 1 ]; then pbest=$pw; fi
done
prhs=$(head -n 1 "$tmp/p20" | cut -d' ' -f2)
tail -n +2 "$tmp/p20" > "$tmp/p20.dphi"
perr=$(err20 "$tmp/p20.dphi")
printf '%-30s %10s %10s %10s\n' run seconds rhs_evals error
printf '%-30s %10.3f %10s %10s\n' "peer DOP853 1e-8" "$pbest" "$prhs" "$perr"
pick= pickw=
# method:rtol[:max-order]; the pick is the fastest run as accurate as the peer
for cfg in cvode-adams:2e-9 cvode-adams:1e-9 cvode-adams:5e-10 cvode-adams:2e-10 cvode-adams:1e-10 \
	cvode-adams:1e-9:6 cvode-adams:5e-10:6 cvode-adams:1e-9:7 cvode-bdf:1e-10 cvode-bdf:5e-11 \
	arkode-erk:1e-7 arkode-erk:5e-8; do
	m=${cfg%%:*} r=${cfg#*:} o=
	case $r in *:*) o=${r#*:} r=${r%%:*} ;; esac
	a=$(echo "$r" | awk '{ printf "%g", $1 * 1e-4 }')
	w=$(best sh -c "'$BIN/simulate' --set delta0_deg=15 --t-end 20 --method $m --rtol $r --atol $a ${o:+--max-order $o} --stats -o '$tmp/o20.txt' 2> '$tmp/st20'")
	grep -v '^#' "$tmp/o20.txt" | awk '{ print $3 }' > "$tmp/o20.dphi"
	e=$(err20 "$tmp/o20.dphi")
	ev=$(sed -n 's/.* \([0-9]*\) rhs evaluations.*/\1/p' "$tmp/st20")
	printf '%-30s %10.3f %10s %10s\n' "ours $m $r${o:+ q<=$o}" "$w" "$ev" "$e"
	if [ "$(echo "$e" | awk -v p="$perr" '{ print ($1 <= p) }')" -eq 1 ] &&
		{ [ -z "$pick" ] || [ "$(echo "$w < $pickw" | bc -l)" -eq 1 ]; }; then pick="$m $r${o:+ q<=$o}" pickw=$w; fi
done
if [ -n "$pick" ]; then
	printf 'simulate vs DOP853 at equal accuracy (ours %s): ratio %.1fx (goal 30x)\n' "$pick" "$(echo "$pbest / $pickw" | bc -l)"
else
	echo "simulate vs DOP853 at equal accuracy: no rung of the ladder is as accurate as the peer"
fi
