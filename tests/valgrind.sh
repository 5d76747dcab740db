#!/bin/sh
# tests/valgrind.sh BUILD: make valgrind.  Memcheck over a representative
# subset: a short simulate run (stdout and -o), simulate failing on a bad
# parameter file and on the integrator, and each library reader behind
# tests/dlcat on small good and bad inputs.  Wanted: the tool's own exit
# status, zero memcheck errors, no definite leaks (--errors-for-leak-kinds=
# definite makes a definite leak an error).  TAP on stdout.
set -u
b=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd)
S="$b/bin/simulate" C="$b/tests/dlcat"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0 bad=0
vg() {  # vg NAME WANT CMD...
	name=$1 want=$2
	shift 2
	n=$((n + 1))
	valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
		--show-leak-kinds=definite --log-file="$tmp/vg.$n" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
	st=$?
	errs=$(grep -c '^==[0-9]*== [A-Z]' "$tmp/vg.$n")
	if [ "$st" -eq "$want" ] && [ "$errs" -eq 0 ]; then
		echo "ok $n - $name: exit $st, 0 memcheck errors, no definite leak"
	else
		bad=1
		echo "not ok $n - $name: exit $st (want $want), memcheck report:"
		head -40 "$tmp/vg.$n" | sed 's/^/#   /'
	fi
}
printf '# tool = simulate\n# columns: t[s] x[m]\n0 1\n\n1 2e-3\n# c\n2 3\n' >"$tmp/good"
printf '# tool = simulate\n# columns: t[s] x[m]\n0 1\n# FAILED: t = 1: boom\n' >"$tmp/failed"
printf '# columns: t x[m\n0 1\n' >"$tmp/badcol"
printf '# columns: t x\n0 \0011\n' >"$tmp/nul"
printf 'L = 1\nL = 2\n' >"$tmp/dup.par"
printf 'delta0_deg = 1\0005\n' >"$tmp/nul.par"
vg "simulate, 0.05 s to stdout" 0 "$S" --t-end 0.05
vg "simulate, 0.05 s to -o FILE" 0 "$S" --t-end 0.05 -o "$tmp/sim.txt"
vg "simulate 2dof with a parameter file" 0 "$S" --model 2dof -p "$top/datasets/params/subcritical.par" --t-end 0.05
vg "simulate, duplicated key" 1 "$S" -p "$tmp/dup.par"
vg "simulate, NUL in a parameter file" 1 "$S" -p "$tmp/nul.par"
vg "simulate, integrator failure (FAILED on stdout)" 3 "$S" --t-end 1 --max-steps 3
vg "simulate, usage error" 2 "$S" --t-end 0x10
vg "stream reader, good" 0 "$C" stream "$tmp/good"
vg "stream reader, the simulate output" 0 "$C" stream "$tmp/sim.txt"
vg "stream reader, FAILED upstream" 1 "$C" stream "$tmp/failed"
vg "stream reader, bad columns line" 1 "$C" stream "$tmp/badcol"
vg "stream reader, NUL byte" 1 "$C" stream "$tmp/nul"
vg "table reader, good, -o FILE" 0 "$C" table -o "$tmp/t.txt" "$tmp/good"
vg "table reader, FAILED upstream, -o FILE" 1 "$C" table -o "$tmp/t2.txt" "$tmp/failed"
vg "LTV reader, the Mathieu dataset" 0 "$C" ltv "$top/datasets/mathieu/damped-tongue.ltv"
vg "LTV reader, not an LTV stream" 1 "$C" ltv "$tmp/good"
vg "parameter reader, the datasets" 0 "$C" params "$top/datasets/params/supercritical.par" "$top/datasets/params/subcritical.par"
vg "parameter reader, duplicated key" 1 "$C" params "$tmp/dup.par"
echo "1..$n"
exit $bad
