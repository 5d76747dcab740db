#!/bin/sh
# bench/drive_bench.sh: what a drive with states costs per integrator step
# against the constant torque (issue 8, item 7: goal at most 10 % more).
# The same spin-up for all: 3-DOF supercritical, delta0 = 15 deg, from rest,
# T_END seconds (default 30); the torque drive at the seed's 31.168 N m, the
# controllers following the ramp that torque gives the rigid line,
# a = 31.168 / J_rigid = 12.77 rad/s^2, with limits that never bind (so the
# trajectories are alike, and the limits' switching functions are still
# evaluated where the drive has them).  Output at 1 Hz: the integration alone.
# Cost per step = the smallest CPU time (user + system, the shell's `times`)
# of 3 runs / steps (simulate --stats), and per right-hand-side evaluation
# likewise; ratio = drive / torque.  CPU time rather than wall time: the
# machine is shared, and a loaded machine stretches wall times unevenly.
# Environment: BIN (tools), T_END.
set -eu
BIN=${BIN:-build/bin}
T_END=${T_END:-60}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# children's CPU seconds so far (second line of `times`: 0m1.234000s 0m0.050000s)
# (`times` in this shell, not in a command substitution's subshell); sets c
cpu() {
	times > "$tmp/times"
	c=$(sed -n 2p "$tmp/times" | awk '{ n = 0; for (i = 1; i <= 2; i++) { split($i, a, "m"); sub(/s/, "", a[2]); n += a[1] * 60 + a[2] } printf "%.6f", n }')
}
common="--set delta0_deg=15 --t-end $T_END --rate 1 --stats"
a=$(echo "31.168 / 2.4406567529330667" | bc -l)  # J_rigid of the supercritical set (header: derived.J_rigid)

# name|options
cases="torque|--torque 31.168
pid|--drive pid --ref-accel $a
pid-Tmax|--drive pid --ref-accel $a --set Tmax=1e9
pid-dc-La|--drive pid-dc --ref-accel $a --set motor_La=0.0276 --set Vmax=1e9"

echo "# drive cost per integrator step: 3-DOF supercritical, delta0 = 15 deg, $T_END s spin-up, rtol 1e-9"
echo "# (smallest CPU time of 3 runs; the machine may be shared: compare within this run only)"
echo "# pid-Tmax, pid-dc-La: limits Tmax = Vmax = 1e9 (never bind; switching functions evaluated);"
echo "# pid-dc-La: the armature equation, motor_La = 27.6 mH (Table 7.1's 27.6 read as mH)"
printf '%-10s %3s %9s %9s %8s %10s %10s %9s\n' drive nx steps rhs cpu_s ns/step ns/rhs ratio/step
ref=
echo "$cases" | while IFS='|' read -r name opts; do
	best=
	for _ in 1 2 3; do
		cpu; t0=$c
		# shellcheck disable=SC2086
		"$BIN/simulate" $common $opts > "$tmp/out" 2> "$tmp/st"
		cpu; t1=$c
		d=$(echo "$t1 - $t0" | bc -l)
		if [ -z "$best" ] || [ "$(echo "$d < $best" | bc -l)" -eq 1 ]; then best=$d; fi
	done
	st=$(sed -n 's/.*: \([0-9]*\) steps.*/\1/p' "$tmp/st")
	ev=$(sed -n 's/.* \([0-9]*\) rhs evaluations.*/\1/p' "$tmp/st")
	# drive states: the columns after the 18 of the torque drive do not say; count from the header
	nx=$(awk '/^# drive = pid/ { p = 2 } /^# Ki2 = / { if ($4 + 0 != 0) p++ } /^# motor_La = / { if ($4 + 0 > 0) m = 1 } END { print p + m + 0 }' "$tmp/out")
	ps=$(echo "$best * 1000000000 / $st" | bc -l)
	pe=$(echo "$best * 1000000000 / $ev" | bc -l)
	[ -n "$ref" ] || ref=$ps
	printf '%-10s %3s %9s %9s %8.3f %10.1f %10.1f %9.3f\n' "$name" "$nx" "$st" "$ev" "$best" "$ps" "$pe" \
		"$(echo "$ps / $ref" | bc -l)"
done
echo "# goal: ratio/step <= 1.10 for the drives with states (pid, pid-dc-La)"
