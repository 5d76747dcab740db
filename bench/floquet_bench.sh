#!/bin/sh
# floquet_bench.sh BIN: floquet (monodromy + eig) and harmonic-balance (Hill
# pencil, dggev) against the SciPy/NumPy peer bench/floquet_peer.py on the
# damped Mathieu equation a = 4.5, q = 1, c = 0.1; ratios printed.  Not a test.
set -eu
BIN=${1:-build/bin}
top=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$BIN/linearize" --model mathieu --set a=4.5 --set q=1 --set c=0.1 | "$BIN/fourier-approx" -n 1 >"$tmp/f.ltv"
reps=20
t0=$(date +%s.%N)
i=0; while [ $i -lt $reps ]; do "$BIN/floquet" "$tmp/f.ltv" >"$tmp/fl"; i=$((i + 1)); done
t1=$(date +%s.%N)
ours=$(echo "($t1 - $t0) / $reps" | bc -l)
integ=$(sed -n 's/^# time: integration \([^ ]*\) s.*/\1/p' "$tmp/fl")
/usr/bin/python3 "$top/bench/floquet_peer.py" 5 >"$tmp/peer"
peer=$(sed -n 's/^peer_monodromy_s //p' "$tmp/peer")
printf 'floquet (process, per run)   %.4g s   in-library integration %s s   peer %s s   ratio (process) %.1f   ratio (library) %.1f\n' \
	"$ours" "$integ" "$peer" "$(echo "$peer / $ours" | bc -l)" "$(echo "$peer / $integ" | bc -l)"
echo "H pencil build_s dggev_s tool_s peer_s ratio_dggev"
for H in 4 16 64; do
	t0=$(date +%s.%N)
	"$BIN/harmonic-balance" -H $H "$tmp/f.ltv" >"$tmp/hb"
	t1=$(date +%s.%N)
	np=$(sed -n 's/^# pencil_size = //p' "$tmp/hb")
	b=$(sed -n 's/^# time: build \([^ ]*\) s, dggev \([^ ]*\) s/\1/p' "$tmp/hb")
	g=$(sed -n 's/^# time: build \([^ ]*\) s, dggev \([^ ]*\) s/\2/p' "$tmp/hb")
	p=$(sed -n "s/^peer_pencil_H${H}_s //p" "$tmp/peer")
	printf '%d %d %s %s %.4g %s %.1f\n' $H "$np" "$b" "$g" "$(echo "$t1 - $t0" | bc -l)" "$p" "$(echo "$p / $g" | bc -l)"
done
