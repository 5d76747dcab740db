#!/bin/sh
# floquet_bench.sh BIN: floquet (monodromy + eig) and harmonic-balance (Hill
# pencil, dggev) against the SciPy/NumPy peer bench/floquet_peer.py on the
# damped Mathieu equation a = 4.5, q = 1, c = 0.1, then on the 3-DOF
# driveline: a 200-point natural-frequency curve and a Campbell diagram
# (wall time, shares), the driveline peer, and the pencil sizes and times
# as H grows against a bare dggev (bench/dggev_bare).  Ratios printed.  Not a test.
# Floquet in the library, both schemes (gauss, the default, and cvode, the
# reference): bench/floquet_time (FT), 200 calls of dl_floquet_compute
# (monodromy, eig, modes, Liouville; the monodromy alone in parentheses),
# median against the peer's mean solve_ivp + eigvals, and best against best
# (less sensitive to other work on a shared machine).
set -eu
BIN=${1:-build/bin}
top=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
calc() { awk "BEGIN { printf \"%.10g\", $1 }"; }   # arithmetic on %g numbers (bc takes no 1e-5)
"$BIN/linearize" --model mathieu --set a=4.5 --set q=1 --set c=0.1 | "$BIN/fourier-approx" -n 1 >"$tmp/f.ltv"
reps=20
t0=$(date +%s.%N)
i=0; while [ $i -lt $reps ]; do "$BIN/floquet" --timings "$tmp/f.ltv" >"$tmp/fl" 2>"$tmp/fl.t"; i=$((i + 1)); done
t1=$(date +%s.%N)
ours=$(calc "($t1 - $t0) / $reps")
integ=$(sed -n 's/^floquet: time: integration \([^ ]*\) s.*/\1/p' "$tmp/fl.t")
/usr/bin/python3 "$top/bench/floquet_peer.py" 5 >"$tmp/peer"
peer=$(sed -n 's/^peer_monodromy_s //p' "$tmp/peer")
printf 'floquet (process, per run)   %.4g s   in-library integration %s s   peer %s s   ratio (process) %.1f   ratio (library) %.1f\n' \
	"$ours" "$integ" "$peer" "$(calc "$peer / $ours")" "$(calc "$peer / $integ")"
FT=${FT:-build/bench/floquet_time}
# library(NAME FILE PEER_MEAN_S PEER_BEST_S): one line per scheme (median
# against the peer's mean, best against best), then the schemes' agreement
library() {
	"$FT" "$2" 200 >"$tmp/ft"
	awk -v name="$1" -v peer="$3" -v pbest="$4" 'NF == 7 {
		printf "%s floquet %-5s %4d steps  per call %.3g ms (best %.3g; monodromy %.3g)  peer %.3g ms (best %.3g)  ratio %.1f (best/best %.1f)\n",
		       name, $1, $2, 1e3 * $4, 1e3 * $5, 1e3 * $6, 1e3 * peer, 1e3 * pbest, peer / $4, pbest / $5 }
	NF == 2 { printf "%s gauss against cvode: max |df| %.3g Hz, max |dmu| %.3g\n", name, $1, $2 }' "$tmp/ft"
}
library mathieu "$tmp/f.ltv" "$peer" "$(sed -n 's/^peer_monodromy_best_s //p' "$tmp/peer")"
echo "H pencil build_s dggev_s tool_s peer_s ratio_dggev"
for H in 4 16 64; do
	t0=$(date +%s.%N)
	"$BIN/harmonic-balance" --timings -H $H "$tmp/f.ltv" >"$tmp/hb" 2>"$tmp/hb.t"
	t1=$(date +%s.%N)
	np=$(sed -n 's/^# pencil_size = //p' "$tmp/hb")
	b=$(sed -n 's/^harmonic-balance: time: build \([^ ]*\) s, dggev \([^ ]*\) s/\1/p' "$tmp/hb.t")
	g=$(sed -n 's/^harmonic-balance: time: build \([^ ]*\) s, dggev \([^ ]*\) s/\2/p' "$tmp/hb.t")
	p=$(sed -n "s/^peer_pencil_H${H}_s //p" "$tmp/peer")
	printf '%d %d %s %s %.4g %s %.1f\n' $H "$np" "$b" "$g" "$(calc "$t1 - $t0")" "$p" "$(calc "$p / $g")"
done

# ---- the driveline (3-DOF supercritical, Omega = 300 rad/s) ----
# DGGEV: bench/dggev_bare (built by mk/ltv.mk) for the overhead around dggev.
par="$top/datasets/params/supercritical.par"
"$BIN/linearize" -p "$par" --omega 300 -o "$tmp/d.ltv"
# A 200-point natural-frequency curve (delta0 = 0..45) and a Campbell
# diagram (Omega = 20..600 step 10), per point linearize + tool processes
# (the seed form's loop in scripts/ch4-sweep still runs so); the shares come
# from the tools' --timings lines ("tool: time: what X s, what Y s").
curve() {  # curve floquet|hill
	awk 'BEGIN { for (j = 0; j < 200; j++) printf "%.10g\n", 45 * j / 199 }' >"$tmp/ds"
	t0=$(date +%s.%N)
	: >"$tmp/times"
	while read -r d; do
		"$BIN/linearize" -p "$par" --set "delta0_deg=$d" --omega 300 -o "$tmp/c.ltv"
		if [ "$1" = floquet ]; then "$BIN/floquet" --timings "$tmp/c.ltv"; else "$BIN/harmonic-balance" --timings -H 8 "$tmp/c.ltv"; fi \
			2>>"$tmp/times" >/dev/null
	done <"$tmp/ds"
	t1=$(date +%s.%N)
	awk -v wall="$(calc "$t1 - $t0")" -v what="$1" '
	{ gsub(/,/, ""); a += $4; b += $(NF - 1) }
	END { printf "curve %-8s 200 points  wall %.3g s  (%.3g s/point)  %s %.3g s (%.0f%%)  %s %.3g s (%.0f%%)  rest: processes, I/O\n",
	      what, wall, wall / 200, what == "floquet" ? "integration" : "build", a, 100 * a / wall,
	      what == "floquet" ? "eig+modes (LAPACK)" : "dggev", b, 100 * b / wall }' "$tmp/times"
}
curve floquet
curve hill
t0=$(date +%s.%N)
: >"$tmp/times"
for w in $(seq 20 10 600); do
	ns=$(awk -v w="$w" 'BEGIN { n = 64; while (n < 2513 / w) n *= 2; print n }')
	"$BIN/linearize" -p "$par" --omega "$w" -o "$tmp/c.ltv"
	"$BIN/floquet" --timings --mode-samples "$ns" "$tmp/c.ltv" 2>>"$tmp/times" >/dev/null
done
t1=$(date +%s.%N)
awk -v wall="$(calc "$t1 - $t0")" '{ gsub(/,/, ""); a += $4; b += $(NF - 1) }
	END { printf "campbell floquet 59 points  wall %.3g s  integration %.3g s (%.0f%%)  eig+modes %.3g s (%.0f%%)\n",
	      wall, a, 100 * a / wall, b, 100 * b / wall }' "$tmp/times"

# floquet on this system, in-library, against the peer's monodromy
"$BIN/floquet" --timings "$tmp/d.ltv" >"$tmp/dfl" 2>"$tmp/dfl.t"
integ=$(sed -n 's/^floquet: time: integration \([^ ]*\) s.*/\1/p' "$tmp/dfl.t")
t0=$(date +%s.%N); i=0; while [ $i -lt $reps ]; do "$BIN/floquet" "$tmp/d.ltv" >/dev/null; i=$((i + 1)); done; t1=$(date +%s.%N)
ours=$(calc "($t1 - $t0) / $reps")
/usr/bin/python3 "$top/bench/floquet_peer.py" 5 "$tmp/d.ltv" 2 4 8 16 >"$tmp/dpeer"
peer=$(sed -n 's/^peer_drive_monodromy_s //p' "$tmp/dpeer")
printf 'driveline floquet (process) %.4g s  in-library integration %s s  peer %s s  ratio (process) %.1f  ratio (library) %.1f  peer max|mu| %s, ours %s\n' \
	"$ours" "$integ" "$peer" "$(calc "$peer / $ours")" "$(calc "$peer / $integ")" \
	"$(sed -n 's/^peer_drive_max_abs_mu //p' "$tmp/dpeer")" "$(sed -n 's/^# max_abs_mu = //p' "$tmp/dfl")"
library driveline "$tmp/d.ltv" "$peer" "$(sed -n 's/^peer_drive_monodromy_best_s //p' "$tmp/dpeer")"
# the 200-point curve in one process (natfreq, Fourier order 16), each scheme
for s in gauss cvode; do
	t0=$(date +%s.%N)
	"$BIN/natfreq" -p "$par" --sweep delta0 --from 0 --to 45 --points 200 --omega 300 --scheme $s --progress -o "$tmp/nf-$s" 2>"$tmp/nf-$s.t"
	t1=$(date +%s.%N)
	printf 'natfreq curve %-5s 200 points  wall %.3g s  %s\n' $s "$(calc "$t1 - $t0")" \
		"$(sed -n 's/^natfreq: time per point: //p' "$tmp/nf-$s.t")"
done
paste "$tmp/nf-gauss" "$tmp/nf-cvode" | awk '!/^#/ && NF { d = $5 - $12; d = d < 0 ? -d : d; if (d > m) m = d }
	END { printf "natfreq curve gauss against cvode: max |df| %.3g Hz\n", m }'
echo "driveline Hill: H np bare_dggev_s eig_pencil_s hill_compute_s pencil/bare hill/bare peer_s ratio(peer/hill)"
for H in 2 4 8 16; do
	r=$("${DGGEV:-build/bench/dggev_bare}" "$tmp/d.ltv" $H 5)
	p=$(sed -n "s/^peer_drive_pencil_H${H}_s //p" "$tmp/dpeer")
	echo "$H $r $p" | awk '{ printf "%d %s %s %s %s %s %s %s %.1f\n", $1, $2, $3, $4, $5, $6, $7, $8, $8 / $5 }'
done
for H in 32; do
	r=$("${DGGEV:-build/bench/dggev_bare}" "$tmp/d.ltv" $H 2)
	echo "$H $r (no peer)"
done
