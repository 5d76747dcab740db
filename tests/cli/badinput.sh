#!/bin/sh
# tests/cli/badinput.sh: the bad-input catalogue (docs/streams.md, "Bad
# input"), walked through every parser: the stream reader (dl_reader, and
# dl_table_read on the same cases), the LTV reader, the parameter reader,
# the number syntax of options, and process safety of -o.
#
# Each case is one test point checking together:
#   - the exit status (1 data, 2 usage, 4 output);
#   - stderr: "prog: " then a message holding the pattern, and no raw
#     control or non-ASCII byte (escaped as \xHH);
#   - with -o FILE: a failure leaves neither FILE nor a temporary beside
#     it; a success leaves FILE;
#   - on stdout: a failure after the header ends the stream with
#     "# FAILED: <the message>".
# The parsers run behind tests/dlcat.c (a test driver with a tool's exit
# path) and, for parameter files and options, behind simulate.
. "$(dirname "$0")/lib.sh"
DLCAT="${DL_BUILD:?}/tests/dlcat"
SIM="$DL_BIN/simulate"
IN="$T_TMP/in"
OUTD="$T_TMP/outd"
mkdir -p "$OUTD"

# check_case NAME WANT PATTERN CMD... (CMD takes "-o FILE" as its first args)
check_case() {
	name=$1 want=$2 pat=$3
	shift 3
	rm -rf "$OUTD" && mkdir -p "$OUTD"
	prog=$(basename "$1")
	"$@" -o "$OUTD/out" >"$T_TMP/so" 2>"$T_TMP/err" </dev/null
	st=$?
	why=
	[ "$st" -eq "$want" ] || why="exit $st, want $want;"
	if [ "$want" -eq 0 ]; then
		[ -s "$OUTD/out" ] || why="$why no output file;"
		[ -s "$T_TMP/err" ] && why="$why stderr not empty;"
	else
		grep -qF -- "$pat" "$T_TMP/err" || why="$why message lacks '$pat';"
		head -1 "$T_TMP/err" | grep -q "^$prog: " || why="$why message not 'prog: ...';"
		[ -e "$OUTD/out" ] && why="$why output file left;"
	fi
	[ -n "$(ls "$OUTD" | grep -v '^out$')" ] && why="$why temporary left: $(ls "$OUTD");"
	LC_ALL=C grep -q '[^ -~]' "$T_TMP/err" && why="$why raw bytes in the message;"
	# the same on stdout: a cut stream ends with the marker
	if [ "$want" -ne 0 ] && [ "$want" -ne 2 ]; then
		"$@" >"$T_TMP/so" 2>/dev/null </dev/null
		last=$(tail -1 "$T_TMP/so")
		case $last in
		"# FAILED: "*"$pat"*) ;;
		*) [ -s "$T_TMP/so" ] && why="$why stdout does not end with '# FAILED: ...$pat';" ;;
		esac
	fi
	if [ -z "$why" ]; then
		t_ok 0 "$name"
	else
		t_ok 1 "$name"
		echo "#   $why stderr: $(head -c 300 "$T_TMP/err" | tr -c '[:print:]\n' '?')"
	fi
}

# stream NAME WANT PATTERN PRINTF-FORMAT: the input through dl_reader;
# table: through dl_table_read too (the same reader below: a few cases)
stream() {
	printf "$4" >"$IN"
	check_case "stream: $1" "$2" "$3" "$DLCAT" stream "$IN"
}
table() {
	stream "$@"
	check_case "table: $1" "$2" "$3" "$DLCAT" table "$IN"
}
ltv() {
	printf "$4" >"$IN"
	check_case "ltv: $1" "$2" "$3" "$DLCAT" ltv "$IN"
}
# params NAME WANT PATTERN PRINTF-FORMAT: through dl_params_load and simulate -p
params() {
	printf "$4" >"$IN"
	check_case "params: $1" "$2" "$3" "$DLCAT" params "$IN"
	check_case "simulate -p: $1" "$2" "$3" "$SIM" --t-end 0.001 -p "$IN"
}

H2='# tool = simulate\n# columns: t[s] x[m]\n'

# ---- number syntax (one policy: decimal only, docs/streams.md "Numbers") ----
table  "decimals, signs, exponents"  0 ""  "$H2"'0 +1\n.5 -2.5e-3\n5. 1E+3\n1e-400 4.9e-324\n'
table  "hex float"                   1 "field 2 (x): '0x1p3' is not a number"  "$H2"'0 0x1p3\n'
stream "hex integer"                 1 "'0x10' is not a number"  "$H2"'0 0x10\n'
stream "inf"                         1 "'inf' is not a number"   "$H2"'0 inf\n'
stream "-infinity"                   1 "'-infinity' is not a number"  "$H2"'0 -infinity\n'
stream "nan"                         1 "'nan' is not a number"   "$H2"'0 nan\n'
stream "nan(payload)"                1 "'nan(1)' is not a number"  "$H2"'0 nan(1)\n'
stream "overflow"                    1 "'1e999' is not finite"   "$H2"'0 1e999\n'
stream "comma decimal"               1 "'1,5' is not a number"   "$H2"'0 1,5\n'
stream "text"                        1 "in:3: field 2 (x): 'abc' is not a number"  "$H2"'0 abc\n'
stream "exponent cut"                1 "'2e' is not a number"    "$H2"'0 2e\n'
stream "number glued to text"        1 "'3m' is not a number"    "$H2"'0 3m\n'
# ---- special values in headers ----
ltv "header value hex"   1 "ndof = '0x1' is not a finite number" '# ltv = fourier\n# ndof = 0x1\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'
ltv "header value nan"   1 "omega = 'nan' is not a finite number" '# ltv = fourier\n# ndof = 1\n# omega = nan\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'
ltv "header value empty" 1 "header value omega is empty" '# ltv = fourier\n# ndof = 1\n# omega =\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'

# ---- stream structure ----
table  "blank lines, tabs, CRLF, comments"  0 "" "$H2"'0\t1\r\n\n# note\n1 2\n\n\n2 3\n'
stream "empty input"                0 ""  ''
stream "header only"                0 ""  "$H2"
table  "ragged row (long)"          1 ":3: 3 fields, the header has 2 columns"  "$H2"'0 1 2\n'
stream "ragged row (short)"         1 ":3: 1 fields, the header has 2 columns"  "$H2"'0\n'
stream "bad column name"            1 ":2: bad column 'x[m'"   '# tool = t\n# columns: t[s] x[m\n0 1\n'
stream "empty columns line"         1 "empty '# columns:' line" '# columns:\n0 1\n'
table  "FAILED among the records"   1 ":5: the input was cut short by a failure upstream (simulate): t = 2: boom" \
	"$H2"'0 1\n1 2\n# FAILED: t = 2: boom\n'
stream "FAILED in the header"       1 "failure upstream (simulate): --rate 0: must be positive" \
	'# tool = simulate\n# FAILED: --rate 0: must be positive\n'
table  "NUL byte"                   1 ":3: NUL byte at byte 3 of the line" "$H2"'0 \0001\n'
stream "UTF-8 byte-order mark"      1 ":1: the file starts with a UTF-8 byte-order mark" '\357\273\277# columns: t\n0\n'
stream "UTF-16 with BOM"            1 "UTF-16 text (byte-order mark FF FE)" '\377\376#\000 \000c\000\n\000'
stream "UTF-16 without BOM"         1 ":1: UTF-16 text (NUL bytes between the characters)" '0\000 \0001\000\n\000'
stream "binary bytes escaped"       1 "field 2 (x): '\\x01\\x1B[2J\\xFF' is not a number" "$H2"'0 \001\033[2J\377\n'
stream "UTF-8 in comments"          0 "" '# note = \316\264 in \302\260\n# columns: t\n0\n'

# ---- sizes ----
printf '# tool = t\n# columns:' >"$IN"; i=0
while [ $i -le 256 ]; do printf ' c%d' $i >>"$IN"; i=$((i + 1)); done; printf '\n' >>"$IN"
check_case "stream: 257 columns" 1 ":2: more than 256 columns" "$DLCAT" stream "$IN"
awk 'BEGIN { for (i = 0; i < 257; i++) printf "%d ", i; print "" }' >"$IN"
check_case "stream: 257 fields, no columns line" 1 ":1: more than 256 columns" "$DLCAT" stream "$IN"
head -c 3000000 /dev/zero | tr '\0' '1' >"$IN"
check_case "stream: unterminated 3 MB line" 1 ":1: line longer than 1048576 bytes" "$DLCAT" stream "$IN"
{ printf '# big = '; head -c 1000000 /dev/zero | tr '\0' 'v'; printf '\n0\n'; } >"$IN"
check_case "stream: 1 MB header value" 0 "" "$DLCAT" stream "$IN"
n=$(grep '^# in.big = ' "$OUTD/out" | wc -c)
t_ok "$([ "$n" -eq 1000012 ] && echo 0 || echo 1)" "stream: the 1 MB value copied whole ($n bytes)"

# ---- inputs that are not files ----
check_case "stream: a directory" 1 ": is a directory, not a stream file" "$DLCAT" stream "$T_TMP"
check_case "stream: a missing file" 1 "/none: cannot open: No such file" "$DLCAT" stream "$T_TMP/none"
check_case "params: a directory (-p DIR)" 1 ": is a directory, not a parameter file" "$DLCAT" params "$T_TMP"
check_case "simulate -p DIR" 1 ": is a directory, not a parameter file" "$SIM" --t-end 0.001 -p "$T_TMP"

# ---- LTV streams ----
LF='# ltv = fourier\n# ndof = 1\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1 Ms_1_1 Cs_1_1 Ks_1_1\n'
ltv "Mathieu, Fourier form"     0 ""  "$LF"'0 1 0.1 1 0 0 0\n1 0 0 -1 0 0 0\n'
ltv "no ltv line"               1 "header has no '# ltv = samples|fourier' line" '# columns: k\n0\n'
ltv "unknown form"              1 "'# ltv = wavelet': want samples or fourier" '# ltv = wavelet\n0\n'
ltv "omega so small the period overflows" 1 "omega = 4.94066e-324: the period 2 pi / omega overflows" \
	'# ltv = fourier\n# ndof = 1\n# omega = 4.9e-324\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'
ltv "omega zero"                1 "omega = 0: the base frequency must be positive" \
	'# ltv = fourier\n# ndof = 1\n# omega = 0\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'
ltv "omega missing"             1 "header has no '# omega = ...' line" \
	'# ltv = fourier\n# ndof = 1\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'
ltv "ndof 1e300"                1 "ndof = 1e+300: want an integer 1..6" \
	'# ltv = fourier\n# ndof = 1e300\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'
ltv "ndof 7"                    1 "ndof = 7: want an integer 1..6" \
	'# ltv = fourier\n# ndof = 7\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'
ltv "ndof 1.5"                  1 "ndof = 1.5: want an integer 1..6" \
	'# ltv = fourier\n# ndof = 1.5\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1 Kc_1_1\n0 1 0 1\n'
ltv "missing entry column"      1 "no column 'Kc_1_1'" \
	'# ltv = fourier\n# ndof = 1\n# omega = 2\n# columns: k Mc_1_1 Cc_1_1\n0 1 0\n'
ltv "harmonics out of order"    1 ":6: k = 2, want 1" "$LF"'0 1 0 1 0 0 0\n2 0 0 1 0 0 0\n'
ltv "sine of harmonic 0"        1 "sine coefficient Ms_1_1 of harmonic 0 is 1, must be 0" "$LF"'0 1 0 1 1 0 0\n'
ltv "no records"                1 "0 records: a fourier stream needs at least 1" "$LF"
ltv "samples not equispaced"    1 ":6: t = 0.5, want 1.5707963267948966" \
	'# ltv = samples\n# ndof = 1\n# omega = 2\n# columns: t[s] M_1_1 C_1_1 K_1_1\n0 1 0 1\n0.5 1 0 1\n'
ltv "one sample"                1 "1 records: a samples stream needs at least 2" \
	'# ltv = samples\n# ndof = 1\n# omega = 2\n# columns: t[s] M_1_1 C_1_1 K_1_1\n0 1 0 1\n'
ltv "FAILED upstream"           1 "failure upstream (linearize): out of memory" \
	'# tool = linearize\n'"$LF"'0 1 0 1 0 0 0\n# FAILED: out of memory\n'
ltv "hex coefficient"           1 "'0x1' is not a number" "$LF"'0 0x1 0 1 0 0 0\n'
ltv "form echoed escaped"       1 "'# ltv = \\x1B[31m': want samples or fourier" '# ltv = \033[31m\n0\n'
check_case "ltv: the hand-written dataset" 0 "" "$DLCAT" ltv "$DL_TOP/datasets/mathieu/damped-tongue.ltv"

# ---- parameter files ----
params "good file"              0 ""  '# comment\n\nL = 0.5 # trailing\r\ndelta0_deg=+1e1\n'
params "NUL byte in a value"    1 ":1: NUL byte at byte 15 of the line" 'delta0_deg = 1\0005\n'
params "duplicated key"         1 ":3: L given twice in this file (first at line 1)" 'L = 1\n\nL = 2\n'
params "unknown key"            1 ":1: unknown parameter 'Lx'" 'Lx = 1\n'
params "not a number"           1 ":1: L: 'three' is not a finite number" 'L = three\n'
params "hex value"              1 "L: '0x1p-1' is not a finite number" 'L = 0x1p-1\n'
params "inf value"              1 "L: 'inf' is not a finite number" 'L = inf\n'
params "empty value"            1 ":1: L has no value" 'L =\n'
params "no '='"                 1 ":1: expected 'key = value', got 'L 1'" 'L 1\n'
params "outside the range"      1 "delta0_deg = 90 is outside its range [0, 90)" 'delta0_deg = 90\n'
params "UTF-8 byte-order mark"  1 ":1: the file starts with a UTF-8 byte-order mark" '\357\273\277L = 1\n'
params "UTF-16"                 1 "UTF-16 text (byte-order mark FF FE)" '\377\376L\000 \000=\000 \0001\000\n\000'
params "binary key escaped"     1 "unknown parameter '\\x1B[2J'" '\033[2J = 1\n'
head -c 2000000 /dev/zero | tr '\0' ' ' >"$IN"
check_case "params: a 2 MB line" 1 ":1: line longer than 1048576 bytes" "$DLCAT" params "$IN"
check_case "params: a missing file" 1 "cannot open parameter file" "$DLCAT" params "$T_TMP/none.par"
# a duplicated key in a file with a long path (fault E: a crash from 95 bytes)
d="$T_TMP"; while [ ${#d} -lt 300 ]; do d="$d/dddddddddddddddddddddddddddddddddddddddd"; done
mkdir -p "$d" && printf 'L = 1\nL = 2\n' >"$d/dup.par"
check_case "params: duplicated key, ${#d}-byte path" 1 "dup.par:2: L given twice in this file (first at line 1)" \
	"$DLCAT" params "$d/dup.par"
check_case "simulate -p: duplicated key, ${#d}-byte path" 1 "dup.par:2: L given twice in this file (first at line 1)" \
	"$SIM" --t-end 0.001 -p "$d/dup.par"

# ---- options: the same number policy ----
check_case "option: --t-end 0x10"    2 "--t-end '0x10': not a finite number" "$SIM"  --t-end 0x10
check_case "option: --t-end inf"     2 "--t-end 'inf': not a finite number" "$SIM" --t-end inf
check_case "option: --t-end nan"     2 "--t-end 'nan': not a finite number" "$SIM" --t-end nan
check_case "option: --max-steps 0x10" 2 "--max-steps '0x10': want an integer" "$SIM" --t-end 0.001 --max-steps 0x10
check_case "option: --max-steps 1e3" 2 "--max-steps '1e3': want an integer" "$SIM" --t-end 0.001 --max-steps 1e3
check_case "option: --digits 1.5"    2 "--digits '1.5': want an integer in 1..17" "$SIM" --t-end 0.001 --digits 1.5
check_case "option: --set L=0x1"     1 "--set: L: '0x1' is not a finite number" "$SIM" --t-end 0.001 --set L=0x1
check_case "number: 1.5"             0 "" "$DLCAT" num 1.5
check_case "number: 0x1p3"           1 "'0x1p3' is not a finite number" "$DLCAT" num 0x1p3
check_case "integer: 0x10"           1 "'0x10' is not an integer" "$DLCAT" long 0x10
# ---- locale: a comma locale in the environment changes nothing ----
LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8 LC_NUMERIC=de_DE.UTF-8 "$DLCAT" num 1.5 2.25e-3 >"$T_TMP/loc" 2>&1
t_ok "$(grep -c '^# value = \(1\.5\|0\.00225\)$' "$T_TMP/loc" | awk '{ print ($1 == 2) ? 0 : 1 }')" \
	"locale: de_DE in the environment, '.' read and written"

# ---- -o targets (more in tests/cli/output.sh) ----
"$DLCAT" num 1 -o "$T_TMP" 2>"$T_TMP/err"; st=$?
t_ok "$([ $st -eq 4 ] && grep -q 'names a directory: give -o a file name' "$T_TMP/err" && echo 0 || echo 1)" \
	"-o a directory: exit 4, named as a directory"
"$DLCAT" num 1 -o "$T_TMP/nodir/x" 2>"$T_TMP/err"; st=$?
t_ok "$([ $st -eq 4 ] && grep -q 'nodir/x: cannot create: No such file' "$T_TMP/err" && echo 0 || echo 1)" \
	"-o in a missing directory: exit 4 before any work"

t_done
