# tests/cli/lib.sh: TAP helpers for the command-line tests (sourced).
# Environment: DL_BIN (tool binaries), DL_TOP (repository top).
: "${DL_BIN:?set DL_BIN to the directory of the tool binaries}"
: "${DL_TOP:?set DL_TOP to the repository top}"
T_N=0
T_FAIL=0
T_TMP=$(mktemp -d)
trap 'rm -rf "$T_TMP"' EXIT
t_ok() {  # t_ok COND_STATUS NAME
	T_N=$((T_N + 1))
	if [ "$1" -eq 0 ]; then echo "ok $T_N - $2"; else echo "not ok $T_N - $2"; T_FAIL=$((T_FAIL + 1)); fi
}
# t_run NAME EXPECTED_STATUS STDERR_SUBSTRING CMD...: run CMD, check exit
# status and that stderr contains the substring.
t_run() {
	name=$1 want=$2 sub=$3
	shift 3
	"$@" >"$T_TMP/out" 2>"$T_TMP/err"
	st=$?
	if [ "$st" -eq "$want" ] && { [ -z "$sub" ] || grep -qF -- "$sub" "$T_TMP/err"; }; then
		t_ok 0 "$name"
	else
		t_ok 1 "$name"
		echo "#   exit $st (want $want), stderr: $(head -c 400 "$T_TMP/err")"
	fi
}
t_done() { echo "1..$T_N"; [ "$T_FAIL" -eq 0 ]; }
# numbers of the data rows of a stream, one column by name
t_col() {  # t_col FILE NAME
	awk -v name="$2" '/^# columns:/ { for (i = 3; i <= NF; i++) { c = $i; sub(/\[.*/, "", c); if (c == name) k = i - 2 } }
	     !/^#/ && NF { print $k }' "$1"
}
