#!/bin/sh
# tests/cli/fuzz.sh: the brief fuzz run of make check: every libFuzzer
# harness of tests/fuzz for DL_FUZZ_SECS seconds (default 5, about 20 s in
# all), zero findings wanted.  The harnesses are built by make fuzz-bin (a
# prerequisite of make check) in the plain build's BUILD/fuzz; the
# sanitized pass of tests/run has none there and skips: the harnesses carry
# their own ASan and UBSan.
: "${DL_BUILD:?}" "${DL_TOP:?}"
if [ ! -x "$DL_BUILD/fuzz/fuzz_stream" ]; then
	echo "1..0 # SKIP no fuzzers in $DL_BUILD/fuzz (built once, in the plain build, by make fuzz-bin)"
	exit 0
fi
exec "$DL_TOP/tests/fuzz/run" "$DL_BUILD/fuzz" "${DL_FUZZ_SECS:-5}"
