#!/bin/sh
# bench/stft_bench.sh: stft against scipy.signal.spectrogram (the peer, same
# signal and options, same run) and against a bare FFTW plan loop (the limit).
# Environment: BIN (stft), BENCH (fftw_loop), N samples [524288], REPS [5].
# Options of every run: hann, nperseg 2048, noverlap 256, detrend constant,
# density, psd, 1 kHz (the seed's resolution).  Prints times and ratios.
set -eu
: "${BIN:?BIN=dir of stft}" "${BENCH:?BENCH=dir of fftw_loop}"
N=${N:-524288}
REPS=${REPS:-5}
PY=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

awk -v n="$N" 'BEGIN { print "# columns: t[s] x[1]"; pi = 3.14159265358979323846
	for (j = 0; j < n; j++) { t = j / 1000
		printf "%.17g %.17g\n", t, sin(2 * pi * (40.3 * t + 30 * t * t)) + 0.3 * cos(2 * pi * 123.4 * t) + 0.7 } }' >"$tmp/sig"

now() { date +%s.%N; }
# best wall time of 3 runs of stft with the given extra options; keeps the
# --timing line of the best run in $tmp/timing
best_stft() {
	best=
	for i in 1 2 3; do
		t0=$(now)
		"$BIN/stft" --timing "$@" "$tmp/sig" >/dev/null 2>"$tmp/t$i"
		t1=$(now)
		w=$(echo "$t0 $t1" | awk '{ printf "%.4f", $2 - $1 }')
		if [ -z "$best" ] || awk -v a="$w" -v b="$best" 'BEGIN { exit !(a < b) }'; then
			best=$w
			cp "$tmp/t$i" "$tmp/timing"
		fi
	done
	echo "$best"
}
field() { sed -n "s/.* $1 \([0-9.]*\) s.*/\1/p" "$tmp/timing"; }

echo "# stft benchmark: N = $N samples at 1 kHz, nperseg 2048, noverlap 256, hann, psd, density"
echo "# machine: $(nproc) cores, $(uname -m); $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"

text=$(best_stft)
t_read=$(field read); t_fft=$(field transform); t_write=$(field write)
bin=$(best_stft --binary)
b_read=$(field read); b_fft=$(field transform); b_write=$(field write)
set -- $("$BENCH/fftw_loop" "$N" 2048 256 "$REPS" 2>/dev/null)
bare=$1 engine=$2 frames=$3
set -- $("$BENCH/fftw_loop" "$N" 2048 256 "$REPS" measure 2>/dev/null)
bare_m=$1 engine_m=$2
if "$PY" -c 'import scipy' 2>/dev/null; then
	set -- $("$PY" "$here/stft_peer.py" "$N" 2048 256 "$REPS" "$tmp/sig")
	sp=$1 sp_e2e=$2
else
	echo "# scipy absent: no peer ratios"
	sp=nan sp_e2e=nan
fi

awk -v text="$text" -v tr="$t_read" -v tf="$t_fft" -v tw="$t_write" \
    -v bin="$bin" -v br="$b_read" -v bf="$b_fft" -v bw="$b_write" \
    -v bare="$bare" -v eng="$engine" -v bare_m="$bare_m" -v eng_m="$engine_m" -v frames="$frames" \
    -v sp="$sp" -v sp_e2e="$sp_e2e" 'BEGIN {
	printf "frames                         %d x 1025 bins\n", frames
	printf "transform work (in memory, best of runs)\n"
	printf "  bare FFTW loop, estimate     %.6f s\n", bare
	printf "  stft engine, estimate        %.6f s   engine / bare   %.2f (goal <= 1.3)\n", eng, eng / bare
	printf "  bare FFTW loop, measure      %.6f s\n", bare_m
	printf "  stft engine, measure         %.6f s   engine / bare   %.2f\n", eng_m, eng_m / bare_m
	printf "  scipy.signal.spectrogram     %.6f s   scipy / engine  %.1f (goal >= 20)\n", sp, sp / eng
	printf "end to end (file in, stream out to /dev/null, wall)\n"
	printf "  stft text                    %.4f s   read %.4f, transform %.4f, write %.4f: text I/O %.1f%%\n", text, tr, tf, tw, 100 * (tr + tw) / text
	printf "  stft --binary                %.4f s   read %.4f, transform %.4f, write %.4f: text I/O %.1f%%\n", bin, br, bf, bw, 100 * br / bin
	printf "  scipy loadtxt+spectrogram+savetxt %.4f s   scipy / stft text %.1f, / stft --binary %.1f\n", sp_e2e, sp_e2e / text, sp_e2e / bin
}'
