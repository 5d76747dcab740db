#!/bin/sh
# stft and ridges end to end: streams in and out, header, blocks, binary
# form, bad streams and command lines (exit status, message), /dev/full,
# -o atomic, a chirp's ridge within a bin, order lines, and the cross-check
# against scipy.signal.spectrogram (tests/scipy/stft_check.py).
. "$(dirname "$0")/lib.sh"
S="$DL_BIN/stft"
R="$DL_BIN/ridges"
PY=/usr/bin/python3

# signals: 5 s of a tone + offset at 1 kHz; a 20 s chirp 40..440 Hz + a 300 Hz tone
awk 'BEGIN { print "# tool = test"; print "# columns: t[s] x[rad/s]"; pi = 3.14159265358979
	for (i = 0; i < 5000; i++) printf "%.17g %.17g\n", i / 1000, 1 + sin(2 * pi * 50.3 * i / 1000) }' >"$T_TMP/tone"
awk 'BEGIN { print "# columns: t[s] x[rad/s] y[rad]"; pi = 3.14159265358979
	for (i = 0; i < 20000; i++) { t = i / 1000
		printf "%.17g %.17g 0\n", t, sin(2 * pi * (40 * t + 10 * t * t)) + 0.5 * sin(2 * pi * 300 * t) } }' >"$T_TMP/chirp"

# ---- command line ----
"$S" --help >"$T_TMP/out" 2>"$T_TMP/err" && grep -q '^usage: stft' "$T_TMP/out" && [ ! -s "$T_TMP/err" ]
t_ok $? "--help: usage on stdout, exit 0"
[ "$("$S" --version)" = "stft $(sed -n 's/^VERSION *= *//p' "$DL_TOP/config.mk")" ]
t_ok $? "--version prints the version of config.mk"
t_run "unknown option: exit 2" 2 "stft: unknown option '--bogus'" "$S" --bogus "$T_TMP/tone"
"$S" --nperseg 0 --window tukey --mode x --detrend q "$T_TMP/tone" 2>"$T_TMP/err"
[ $? -eq 2 ] && [ "$(grep -c '^stft: ' "$T_TMP/err")" -eq 5 ] && [ "$(tail -n 1 "$T_TMP/err")" = "stft: try 'stft --help'" ]
t_ok $? "every bad option reported, then 'try --help' and exit 2"
t_run "--nperseg 0: the range in the message" 2 "stft: --nperseg '0': want an integer in 1..268435456" "$S" --nperseg 0 "$T_TMP/tone"
t_run "--nfft above the cap: the cap in the message" 2 "--nfft '268435457': want an integer in 1..268435456" \
	"$S" --nfft 268435457 "$T_TMP/tone"
t_run "--noverlap -1: the range in the message" 2 "--noverlap '-1': want an integer in 0..268435456" "$S" --noverlap -1 "$T_TMP/tone"
t_run "--digits 18: the range in the message" 2 "--digits '18': want an integer in 1..17" "$S" --digits 18 "$T_TMP/tone"
t_run "--fs 5e-324 (1/fs overflows): exit 2 with the range" 2 "stft: --fs 5e-324: must be in [5.56268e-309, 1.79769e+308]" \
	"$S" --fs 5e-324 "$T_TMP/tone"
t_run "--noverlap >= nperseg: exit 2" 2 "must be less than nperseg" "$S" --nperseg 64 --noverlap 64 "$T_TMP/tone"
t_run "--nfft < nperseg: exit 2" 2 "--nfft 32: must be at least nperseg" "$S" --nperseg 64 --nfft 32 "$T_TMP/tone"
t_run "--db with --mode angle: exit 2" 2 "--db: only with" "$S" --mode angle --db "$T_TMP/tone"
t_run "kaiser needs a beta: exit 2" 2 "kaiser:BETA" "$S" --window kaiser "$T_TMP/tone"
t_run "two data columns and no -c: say which" 2 "choose the column to transform with -c NAME (one of: x y)" "$S" "$T_TMP/chirp"
awk '/^# columns:/ { print $0 " z"; next } { print $0 " 1" }' "$T_TMP/chirp" >"$T_TMP/chirp3"
t_run "three data columns and no -c: say which (not the last silently)" 2 "(one of: x y z)" "$S" "$T_TMP/chirp3"

# ---- bad streams ----
t_run "missing column: exit 1" 1 "no column 'nope' (columns: t x)" "$S" -c nope "$T_TMP/tone"
printf '# columns: t[s] x\n0 1\n0.001 abc\n' >"$T_TMP/bad"
t_run "text in a number: exit 1, file:line" 1 "bad:3: field 2 (x): 'abc' is not a number" "$S" "$T_TMP/bad"
printf '# columns: t[s] x\n0 1\n0.001 nan\n' >"$T_TMP/bad"
t_run "NaN: exit 1" 1 "bad:3: field 2 (x): 'nan' is not a number" "$S" "$T_TMP/bad"
awk 'BEGIN { print "# columns: t[s] x"; for (i = 0; i < 3000; i++) print (i < 1500 ? i : i + 1) / 1000, i % 7 }' >"$T_TMP/gap"
t_run "non-uniform time (a dropped sample): exit 1 with its line" 1 "gap:1502: time 1.5009999999999999 is off the uniform grid" "$S" "$T_TMP/gap"
printf '# columns: t[s] x\n0 1\n0 2\n' >"$T_TMP/bad"
t_run "time that does not increase: exit 1" 1 "bad:3: time 0 does not increase" "$S" "$T_TMP/bad"
head -n 1000 "$T_TMP/tone" >"$T_TMP/short"
t_run "too few samples: exit 1, said clearly" 1 \
	"stft: $T_TMP/short: 998 samples, fewer than one segment (nperseg = 2048): give a longer record or a smaller --nperseg" \
	"$S" "$T_TMP/short"
# issue 10 fault D: no inf or nan record, ever; the cause said, and the stream marked
noinf() { ! grep -v '^#' "$T_TMP/out" | grep -qi 'inf\|nan'; }
failed() { [ "$(tail -n 1 "$T_TMP/out" | cut -c 1-10)" = '# FAILED: ' ]; }
printf '# columns: t[s] x\n0 1\n' >"$T_TMP/one"
t_run "one sample, --nperseg 1, rate from the time column: exit 1" 1 "one: 1 record: a time grid needs two" \
	"$S" --nperseg 1 "$T_TMP/one"
noinf && failed
t_ok $? "... no inf/nan record, stdout ends with # FAILED:"
"$S" --nperseg 1 --fs 10 "$T_TMP/one" >"$T_TMP/out" && grep -q '^0.05 0 0$' "$T_TMP/out"
t_ok $? "one sample with --fs: one frame of one bin, at t = 0.5/fs"
printf '# columns: t[s] x\n0 1\n5e-324 2\n1e-323 3\n' >"$T_TMP/tiny"
t_run "a time step of 5e-324 s: exit 1, the line named" 1 "tiny:3: time step 4.94e-324 s is below the smallest normal double" \
	"$S" --nperseg 2 "$T_TMP/tiny"
noinf && failed
t_ok $? "... no inf/nan record, stdout ends with # FAILED:"
printf '# columns: t[s] x\n0 1\n1 2\n2 3\n' >"$T_TMP/three"
t_run "--fs 1e-308: the frame values overflow: exit 3" 3 "three: frame at t = 1e+308 s: bin 0 (0 Hz) overflows a double" \
	"$S" --nperseg 2 --fs 1e-308 "$T_TMP/three"
noinf && failed
t_ok $? "... no inf/nan record, stdout ends with # FAILED:"
# kaiser:100 on 3 points: sum w^2 = 2.3e-5, so 1/(fs sum w^2) overflows at fs 1e-305
t_run "the scale 1/(fs sum w^2) overflows: exit 3 before any record" 3 "the scale 1/(fs sum w^2)" \
	"$S" --nperseg 3 --window kaiser:100 --fs 1e-305 "$T_TMP/three"
noinf && failed
t_ok $? "... no inf/nan record, stdout ends with # FAILED:"
t_run "--fs 1e-308 --nperseg 1: the last frame's time overflows: exit 3" 3 "the time of frame 3, t0 + inf s, overflows a double" \
	"$S" --nperseg 1 --fs 1e-308 "$T_TMP/three"
# 1e300: |X|^2 overflows (psd); 1.5e308: X itself (every mode)
printf '# columns: t[s] x\n0 1e300\n1 -1e300\n2 1e300\n3 -1e300\n' >"$T_TMP/big"
sed 's/1e300/1.5e308/' "$T_TMP/big" >"$T_TMP/huge"
for m in "big psd" "big psd --db" "huge magnitude --db" "huge angle" "huge complex"; do
	set -- $m
	f=$1 mode=$2
	shift 2
	t_run "--mode $mode $* on $f values: exit 3" 3 "overflows a double: scale the input down" \
		"$S" --nperseg 4 --mode "$mode" "$@" "$T_TMP/$f"
	noinf && failed
	t_ok $? "... no inf/nan record, stdout ends with # FAILED:"
done
awk 'NR > 2 { print $2 }' "$T_TMP/tone" >"$T_TMP/bare"
t_run "no time column and no --fs: exit 1" 1 "no time column 't' to take the sample rate from: give --fs" "$S" "$T_TMP/bare"
"$S" --fs 1000 "$T_TMP/bare" >"$T_TMP/a" && "$S" "$T_TMP/tone" >"$T_TMP/b"
diff "$(: )$T_TMP/a" "$T_TMP/b" | grep -v '^[<>] # \(input\|fs_from\|column\|in\.tool\)' | grep -q '^[<>]'
t_ok $((! $?)) "--fs on a bare column gives the numbers of the timed stream"

# ---- output ----
"$S" "$T_TMP/tone" >"$T_TMP/a" 2>"$T_TMP/err"
t_ok $? "default options run"
for k in window nperseg noverlap nfft detrend scaling mode db fs coherent_gain enbw_bins enbw_hz convention; do
	grep -q "^# $k = " "$T_TMP/a" || echo "# missing header key $k"
done | { ! grep -q .; }
t_ok $? "header records every option, fs, coherent gain, ENBW and the convention"
grep -q '^# df = 0.48828125$' "$T_TMP/a" && grep -q '^# nperseg = 2048$' "$T_TMP/a" && grep -q '^# noverlap = 256$' "$T_TMP/a"
t_ok $? "default resolution as the seed: 2048 points at 1 kHz, 0.48828 Hz bins, noverlap nperseg/8"
grep -q '^# columns: t\[s\] f\[Hz\] psd\[(rad/s)^2/Hz\]$' "$T_TMP/a" && grep -q '^# in.tool = test$' "$T_TMP/a"
t_ok $? "columns with units; input provenance as in.*"
# 5000 samples, step 1792: 2 frames of 1025 bins, one blank line between
awk '!/^#/ { if (NF) n++; else b++ } END { exit !(n == 2050 && b == 1) }' "$T_TMP/a"
t_ok $? "one block per frame: 2 x 1025 rows, blank line between"
awk '!/^#/ && NF && $1 != last { last = $1; v = v " " $1 } END { split(v, a, " "); exit !(a[1] == 1.024 && a[2] - 2.816 < 1e-12 && 2.816 - a[2] < 1e-12) }' "$T_TMP/a"
t_ok $? "frame times at segment centres: 1.024, 2.816 s"
[ ! -s "$T_TMP/err" ]
t_ok $? "silent on stderr"
"$S" "$T_TMP/tone" >/dev/full 2>"$T_TMP/err"
[ $? -ne 0 ] && grep -q '^stft: stdout: write error' "$T_TMP/err"
t_ok $? "/dev/full: write error, non-zero exit"
"$S" -c nope -o "$T_TMP/o" "$T_TMP/tone" 2>/dev/null
[ $? -eq 1 ] && [ ! -e "$T_TMP/o" ] && ! ls "$T_TMP"/o.tmp* >/dev/null 2>&1
t_ok $? "-o: a failed run leaves no file"
"$S" -o "$T_TMP/o" "$T_TMP/tone" && cmp -s "$T_TMP/o" "$T_TMP/a"
t_ok $? "-o FILE: same bytes as stdout"
[ "$(umask 022; "$S" -o "$T_TMP/o2" "$T_TMP/tone" && stat -c %a "$T_TMP/o2")" = 644 ]
t_ok $? "-o FILE: mode from the umask (644), not mkstemp's 600"
printf '# columns: t[s] x\n0 1\n0.001 abc\n' >"$T_TMP/badnum"
t_run "-o that cannot be created is refused before the input is read (exit 4, not the bad record's 1)" 4 \
	"stft: $T_TMP/no/dir/o: cannot create" "$S" -o "$T_TMP/no/dir/o" "$T_TMP/badnum"
"$S" -o "$T_TMP/o3" "$T_TMP/badnum" 2>/dev/null
[ $? -eq 1 ] && [ ! -e "$T_TMP/o3" ] && ! ls "$T_TMP"/o3.tmp* >/dev/null 2>&1
t_ok $? "-o opened first: a bad record after it still leaves no file"
"$S" --binary -o "$T_TMP/bin" "$T_TMP/tone"
skip=$(sed -n 's/^# binary_skip = //p' "$T_TMP/bin" | head -n 1)
[ "$(wc -c <"$T_TMP/bin")" -eq $((skip + 2050 * 3 * 8)) ] && [ $((skip % 512)) -eq 0 ] &&
	[ "$(head -c "$skip" "$T_TMP/bin" | tail -c 1 | od -An -c | tr -d ' ')" = '\n' ]
t_ok $? "--binary: text header padded to binary_skip, then 2050 records of 3 float64"
od -An -tf8 -j "$skip" -N 48 "$T_TMP/bin" | awk '{ v = v " " $1 " " $2 } END { split(v, a, " "); exit !(a[1] == 1.024 && a[2] == 0 && a[4] == 1.024 && a[5] == 0.48828125) }'
t_ok $? "--binary: first records are (t, f, value) = (1.024, 0, .), (1.024, 0.488, .)"
if command -v gnuplot >/dev/null 2>&1; then
	plot=$(sed -n 's/^# gnuplot = //p' "$T_TMP/bin" | sed "s|'FILE'|'$T_TMP/bin'|")
	gnuplot -e "set term dumb; set output '/dev/null'; set pm3d map; $plot" 2>"$T_TMP/err"
	t_ok $? "--binary: gnuplot reads it with the command in the header"
else
	echo "ok $((T_N += 1)) # skip gnuplot absent"
fi
"$S" --nperseg 256 --mode complex "$T_TMP/tone" | awk '/^# columns:/ { c = $0 } !/^#/ && NF { n = NF } END { exit !(n == 4 && c ~ /re\[.*\] im\[/) }'
t_ok $? "--mode complex: t f re im"
LC_ALL=de_DE.UTF-8 LC_NUMERIC=de_DE.UTF-8 "$S" --nperseg 256 "$T_TMP/tone" | grep -v '^#' | grep -q ','
t_ok $((! $?)) "a comma locale in the environment changes nothing"

# ---- ridges ----
"$R" --help | grep -q '^usage: ridges'
t_ok $? "ridges --help"
t_run "ridges: bad band: exit 2" 2 "ridges: --band '5': want LO:HI" "$R" --band 5 "$T_TMP/a"
t_run "ridges: --orders without --speed: exit 2" 2 "--orders needs --speed" "$R" --orders 2 "$T_TMP/a"
"$S" --nperseg 256 --mode complex "$T_TMP/tone" >"$T_TMP/c"
t_run "ridges: complex stream refused" 1 "peaks need --mode psd or magnitude" "$R" "$T_TMP/c"
"$S" -c x --nperseg 512 "$T_TMP/chirp" | "$R" --band 0:250 --band 250:500 >"$T_TMP/r"
t_ok $? "stft | ridges on a chirp and a tone"
# instantaneous frequency 40 + 20 t at the frame centres, bin 1000/512 Hz
awk '!/^#/ && NF { fi = 40 + 20 * $1; if (fi > 240 || fi < 50) next; e = $2 - fi; e = e < 0 ? -e : e; if (e > m) m = e
	e = $5 - 300; e = e < 0 ? -e : e; if (e > m2) m2 = e; n++ }
	END { printf "# chirp: worst %.4f Hz, tone worst %.4f Hz, bin 1.953 Hz, %d frames\n", m, m2, n; exit !(n > 10 && m < 1000 / 512 && m2 < 0.1) }' "$T_TMP/r"
t_ok $? "chirp's instantaneous frequency within one bin; tone ridge on 300 Hz"
"$S" -c x --nperseg 512 --db "$T_TMP/chirp" | "$R" --band 250:500 |
	awk '!/^#/ && NF { fi = 40 + 20 * $1; if (fi > 220 && fi < 510) next; e = $2 - 300; if (e < 0) e = -e; if (e > m) m = e; n++ } END { exit !(n > 5 && m < 0.1) }'
t_ok $? "ridges on --db input (parabola on dB values)"
awk 'BEGIN { print "# columns: t[s] w[rad/s]"; for (i = 0; i <= 20000; i++) printf "%.17g %.17g\n", i / 1000, 2 * 3.14159265358979 * (20 + 10 * i / 1000) }' >"$T_TMP/speed"
"$S" -c x --nperseg 512 "$T_TMP/chirp" | "$R" --speed "$T_TMP/speed" --orders 2,4 >"$T_TMP/r"
awk '/^# columns:/ { ok = ($0 ~ /speed\[Hz\] order2\[Hz\] order4\[Hz\]$/) } !/^#/ && NF { s = 20 + 10 * $1; d = $(NF - 2) - s; if (d < 0) d = -d; if (d > m) m = d
	if ($(NF - 1) != 2 * $(NF - 2) || $NF != 4 * $(NF - 2)) ok = 0 } END { exit !(ok && m < 0.01) }' "$T_TMP/r"
t_ok $? "order lines: speed in Hz from rad/s, averaged over the segment; 2x, 4x"
head -n 500 "$T_TMP/speed" >"$T_TMP/speed.short"
t_run "ridges: frames outside the speed stream's range: exit 1" 1 "ridges: frame at t = 1.024 s is outside the speed stream (0 to 0.498 s)" \
	"$R" --speed "$T_TMP/speed.short" "$T_TMP/a"
"$R" "$T_TMP/a" >/dev/full 2>/dev/null
t_ok $((! $?)) "ridges: /dev/full gives a non-zero exit"
t_run "ridges: --ridges 17: the cap in the message" 2 "ridges: --ridges '17': want an integer in 1..16" "$R" --ridges 17 "$T_TMP/a"
t_run "ridges: --digits 0: the range in the message" 2 "ridges: --digits '0': want an integer in 1..17" "$R" --digits 0 "$T_TMP/a"
# issue 10 fault C: a ragged row inside the second frame, after the first frame's row was written
awk '!/^#/ && !NF { b = 1 } !/^#/ && NF && b && b++ == 2 { print $0 " 7"; next } { print }' "$T_TMP/a" >"$T_TMP/ragged"
ln=$(grep -n ' 7$' "$T_TMP/ragged" | cut -d: -f1)
t_run "ridges: a ragged spectrogram row: exit 1 with file and line" 1 "ragged:$ln: 4 fields, the header has 3 columns" "$R" "$T_TMP/ragged"
[ "$(grep -vc '^#' "$T_TMP/out")" -eq 1 ] && [ "$(tail -n 1 "$T_TMP/out")" = "# FAILED: $T_TMP/ragged:$ln: 4 fields, the header has 3 columns" ]
t_ok $? "... the row written before it is followed by # FAILED: on stdout"
t_run "ridges: no peak in the summary window: exit 1" 1 "found no peak in any frame of the window 100 to inf s" \
	"$R" --summary median --window 100: "$T_TMP/a"
[ "$(grep -vc '^#' "$T_TMP/out")" -eq 0 ] && tail -n 1 "$T_TMP/out" | grep -q '^# FAILED: .*found no peak'
t_ok $? "... a header-only stdout ends with # FAILED:"
t_run "ridges: -o that cannot be created is refused before the speed stream is read" 4 "ridges: $T_TMP/no/dir/r: cannot create" \
	"$R" --speed "$T_TMP/badnum" -o "$T_TMP/no/dir/r" "$T_TMP/a"
t_run "ridges: a speed stream with two speed columns and no --speed-col: say which" 2 \
	"choose the speed column with --speed-col NAME (one of: x y)" "$R" --speed "$T_TMP/chirp" "$T_TMP/a"

# ---- scipy ----
if [ -x "$PY" ]; then
	"$PY" "$DL_TOP/tests/scipy/stft_check.py" "$S" "$T_TMP/scipy" >"$T_TMP/py" 2>&1
	st=$?
else
	st=77
	echo "# $PY absent" >"$T_TMP/py"
fi
if [ "$st" -eq 77 ]; then
	echo "ok $((T_N += 1)) # skip scipy absent: $(tail -n 1 "$T_TMP/py")"
else
	grep -v '^# ok ' "$T_TMP/py"
	t_ok "$st" "stft equals scipy.signal.spectrogram on every option combination (tests/scipy/stft_check.py)"
fi
t_done
