#!/bin/sh
# natfreq: the in-process sweep gives the numbers of the linearize | floquet
# and linearize | harmonic-balance pipelines.
. "$(dirname "$0")/lib.sh"
N="$DL_BIN/natfreq"
P="$DL_TOP/datasets/params"

"$N" -p "$P/supercritical.par" --sweep delta0 --from 15 --to 30 --points 2 --omega 300 --order -1 >"$T_TMP/a"
t_ok $? "two-point delta0 sweep"
grep -q '^# columns: delta0_deg\[deg\] Omega\[rad/s\] re_lambda\[1/s\] im_lambda\[rad/s\] f_hz\[Hz\] abs_mu\[1\] weight\[1\]' "$T_TMP/a"
t_ok $? "columns named with units"
[ "$(awk '!/^#/ && NF' "$T_TMP/a" | wc -l)" -eq 12 ] && [ "$(awk '!/^#/ && !NF' "$T_TMP/a" | wc -l)" -eq 1 ]
t_ok $? "two blocks of six exponents, a blank line between"
# the same point through the pipeline (64 samples, full order, mode samples 64)
"$DL_BIN/linearize" -p "$P/supercritical.par" --set delta0_deg=30 --omega 300 | "$DL_BIN/floquet" >"$T_TMP/f"
awk '!/^#/ && NF && $1 == 30 { print $5 }' "$T_TMP/a" | sort -g >"$T_TMP/f1"
awk '!/^#/ && NF { print $6 }' "$T_TMP/f" | sort -g >"$T_TMP/f2"
paste "$T_TMP/f1" "$T_TMP/f2" | awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > 1e-9) bad = 1 } END { exit bad }'
t_ok $? "frequencies equal those of linearize | floquet to 1e-9 Hz"
"$N" -p "$P/supercritical.par" --sweep omega --from 300 --to 300 --points 1 --solver hill -H 8 >"$T_TMP/h"
awk '!/^#/ && NF && $5 > 100 { f = $5 } END { exit !(f > 127.19 && f < 127.21) }' "$T_TMP/h"
t_ok $? "Hill H = 8: torsional 127.20 Hz at 300 rad/s, 15 deg"
"$N" -p "$P/supercritical.par" --sweep omega --from 347 --to 347 --points 1 --set delta0_deg=15 --about orbit >"$T_TMP/o"
awk '!/^#/ && NF { d = $6 - 1; if (d < 0) d = -d; if (d < m || m == "") m = d } END { exit !(m < 1e-8) }' "$T_TMP/o"
t_ok $? "about the orbit one multiplier is 1 to 1e-8"
for s in gauss cvode; do
	"$N" -p "$P/subcritical.par" --sweep omega --from 40 --to 600 --points 3 --scheme $s | grep -v '^#' >"$T_TMP/s-$s"
done
paste "$T_TMP/s-gauss" "$T_TMP/s-cvode" | awk 'NF { n++; d = $5 - $12; if (d < 0) d = -d; if (d > 1e-6) bad = 1 }
	END { exit bad || n != 18 }'
t_ok $? "--scheme gauss and cvode: frequencies agree to 1e-6 Hz (subcritical, 40..600 rad/s)"
t_run "bad scheme" 2 "--scheme x: want gauss or cvode" "$N" --sweep delta0 --from 0 --to 1 --scheme x
t_run "sweep required" 2 "--sweep, --from and --to are required" "$N"
t_run "bad sweep" 2 "--sweep x: want delta0 or omega" "$N" --sweep x --from 0 --to 1
t_run "delta0 range" 2 "delta0 must stay within [0, 90) deg" "$N" --sweep delta0 --from 0 --to 95
t_run "order above samples/2" 2 "--order 40 above samples/2 = 32" "$N" --sweep delta0 --from 0 --to 1 --order 40
if [ -w /dev/full ]; then
	t_run "write error" 4 "write error" sh -c "'$N' --sweep delta0 --from 10 --to 10 --points 1 > /dev/full"
fi
t_done
