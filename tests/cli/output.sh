#!/bin/sh
# tests/cli/output.sh: -o FILE and the process around it (issue 10).
#   I  SIGINT, SIGTERM, SIGHUP during a run: the temporary beside FILE is
#      removed and the process dies of the signal (status 128 + n), FILE
#      untouched;
#   J  FILE a FIFO (or a device: never tested on a real one) is written in
#      place, as sort -o does, not replaced by a regular file; a symbolic
#      link is followed (the link stays, its target gets the stream); an
#      existing file keeps its mode.
# All files are under a scratch directory in /tmp.
. "$(dirname "$0")/lib.sh"
S="$DL_BIN/simulate"
D="$T_TMP/o"
mkdir -p "$D"

# DEFAULT: perl code that puts SIGINT, SIGHUP, SIGTERM at their default
# action and execs its arguments (a background job of a non-interactive
# shell starts with SIGINT ignored, which the writer, rightly, leaves
# alone); exec keeps the pid, so $! is the tool's
DEFAULT='$SIG{INT} = $SIG{HUP} = $SIG{TERM} = "DEFAULT"; exec @ARGV or exit 127'

# I: one long run per signal, interrupted once its temporary holds data
for sig in INT TERM HUP; do
	rm -rf "$D" && mkdir -p "$D"
	echo "previous" >"$D/run.txt"
	# about 300 s of model time: some 20 s of work, if the signal were lost
	perl -e "$DEFAULT" "$S" --t-end 300 -o "$D/run.txt" 2>/dev/null &
	pid=$!
	i=0
	while [ $i -lt 200 ]; do  # up to 10 s for the temporary to appear and grow
		tmp=$(ls "$D" | grep 'run.txt.tmp' | head -1)
		[ -n "$tmp" ] && [ "$(wc -c <"$D/$tmp")" -gt 100000 ] && break
		sleep 0.05
		i=$((i + 1))
	done
	kill -s "$sig" "$pid"
	( sleep 30; kill -9 "$pid" 2>/dev/null ) &  # a watchdog, should the signal not end it
	wd=$!
	wait "$pid" 2>/dev/null
	st=$?
	kill "$wd" 2>/dev/null
	case $sig in INT) want=130 ;; TERM) want=143 ;; HUP) want=129 ;; esac
	left=$(ls "$D" | grep -v '^run.txt$')
	[ "$st" -eq "$want" ] && [ -z "$left" ] && [ "$(cat "$D/run.txt")" = previous ] && [ -n "$tmp" ]
	t_ok $? "SIG$sig during a run: status $st (want $want), temporary removed (left: '${left:-none}'), file untouched"
done

# a signal the caller ignores stays ignored (nohup): the run completes
rm -rf "$D" && mkdir -p "$D"
(trap '' HUP; exec "$S" --t-end 0.3 -o "$D/hup.txt") &
pid=$!
sleep 0.1
kill -s HUP "$pid" 2>/dev/null
wait "$pid"
st=$?
[ "$st" -eq 0 ] && [ -s "$D/hup.txt" ] && [ "$(ls "$D")" = hup.txt ]
t_ok $? "SIGHUP ignored by the caller (nohup): the run completes (status $st)"

# J: a FIFO is written in place
rm -rf "$D" && mkdir -p "$D"
mkfifo "$D/fifo"
timeout 20 cat "$D/fifo" >"$D/got" &
cpid=$!
"$S" --t-end 0.01 -o "$D/fifo"
st=$?
[ -p "$D/fifo" ] || kill "$cpid" 2>/dev/null  # replaced: nobody will open it
wait "$cpid"
[ "$st" -eq 0 ] && [ -p "$D/fifo" ] && grep -q '^# tool = simulate' "$D/got" && [ "$(grep -c '^[0-9]' "$D/got")" -eq 11 ] &&
	[ "$(ls "$D" | sort | tr '\n' ' ')" = "fifo got " ]
t_ok $? "-o FIFO: written in place, still a FIFO, the reader got the 11 records"

# a failed run into a FIFO: the stream ends with the marker (the reader learns of it)
timeout 20 cat "$D/fifo" >"$D/got" &
cpid=$!
"$S" --t-end 5 --max-steps 3 -o "$D/fifo" 2>/dev/null
st=$?
wait "$cpid"
[ "$st" -eq 3 ] && [ -p "$D/fifo" ] && tail -1 "$D/got" | grep -q '^# FAILED: '
t_ok $? "-o FIFO, failed run: exit $st, the stream ends with '# FAILED:'"

# J: a symbolic link is followed, and stays a link
rm -rf "$D" && mkdir -p "$D/sub"
echo old >"$D/sub/target.txt"
ln -s sub/target.txt "$D/link"
"$S" --t-end 0.01 -o "$D/link"
[ $? -eq 0 ] && [ -L "$D/link" ] && [ "$(readlink "$D/link")" = sub/target.txt ] &&
	grep -q '^# tool = simulate' "$D/sub/target.txt" && [ -z "$(ls "$D/sub" | grep -v '^target.txt$')" ]
t_ok $? "-o SYMLINK: the link stays, its target gets the stream"
# a dangling link: its target is created
ln -s new.txt "$D/dangling"
"$S" --t-end 0.01 -o "$D/dangling"
[ $? -eq 0 ] && [ -L "$D/dangling" ] && grep -q '^# tool = simulate' "$D/new.txt"
t_ok $? "-o dangling SYMLINK: the target is created, the link stays"
# a chain of two links
ln -s link "$D/link2"
"$S" --t-end 0.02 -o "$D/link2"
[ $? -eq 0 ] && [ -L "$D/link2" ] && [ -L "$D/link" ] && [ "$(grep -c '^[0-9]' "$D/sub/target.txt")" -eq 21 ]
t_ok $? "-o a link to a link: both stay, the final target gets the stream"
# a loop of links
ln -s loopb "$D/loopa" && ln -s loopa "$D/loopb"
"$S" --t-end 0.01 -o "$D/loopa" 2>"$T_TMP/err"
st=$?
[ "$st" -eq 4 ] && grep -q 'loopa: cannot follow the symbolic link: Too many levels' "$T_TMP/err"
t_ok $? "-o a loop of links: exit 4, named ($(head -c 120 "$T_TMP/err"))"

# J: an existing file keeps its mode; a new one gets 0666 & ~umask
rm -rf "$D" && mkdir -p "$D"
echo old >"$D/m.txt"
chmod 640 "$D/m.txt"
"$S" --t-end 0.01 -o "$D/m.txt"
[ "$(stat -c %a "$D/m.txt")" = 640 ] && grep -q '^# tool = simulate' "$D/m.txt"
t_ok $? "-o existing file: mode 640 kept ($(stat -c %a "$D/m.txt"))"
chmod 755 "$D/m.txt"
"$S" --t-end 0.01 -o "$D/m.txt"
[ "$(stat -c %a "$D/m.txt")" = 755 ]
t_ok $? "-o existing file: mode 755 kept"
(umask 027; "$S" --t-end 0.01 -o "$D/new.txt")
[ "$(stat -c %a "$D/new.txt")" = 640 ]
t_ok $? "-o new file under umask 027: mode $(stat -c %a "$D/new.txt") (want 640)"

# a failure keeps the previous file and leaves no temporary
echo previous >"$D/keep.txt"
"$S" --t-end 5 --max-steps 3 -o "$D/keep.txt" 2>/dev/null
[ $? -eq 3 ] && [ "$(cat "$D/keep.txt")" = previous ] && [ -z "$(ls "$D" | grep tmp)" ]
t_ok $? "failed run: the previous file untouched, no temporary"

t_done
