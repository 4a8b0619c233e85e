#!/bin/sh
# cfik_can_replay exits 2 for an unreadable log: a missing file, and one without a frame line.
# usage: replay_unreadable.sh CFIK_CAN_REPLAY SCRATCH_FILE
replay=$1 scratch=$2
printf 'garbage\n(1.0) vcan0 12#\n' > "$scratch"
"$replay" /nonexistent/cfik.log; a=$?
"$replay" "$scratch" --check; b=$?
echo "exit codes: missing file $a, no frame line $b (want 2 2)"
test "$a" -eq 2 && test "$b" -eq 2
