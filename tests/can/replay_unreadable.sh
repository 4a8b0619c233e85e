#!/bin/sh
# cfik_can_replay exits 2 for an unreadable log: a missing file, and one without a frame line.
# usage: replay_unreadable.sh SCRATCH_FILE [EMULATOR ARGS...] CFIK_CAN_REPLAY
#   (a cross build passes its CMAKE_CROSSCOMPILING_EMULATOR, e.g. qemu-arm -L /usr/arm-linux-gnueabihf)
scratch=$1
shift
printf 'garbage\n(1.0) vcan0 12#\n' > "$scratch"
"$@" /nonexistent/cfik.log; a=$?
"$@" "$scratch" --check; b=$?
echo "exit codes: missing file $a, no frame line $b (want 2 2)"
test "$a" -eq 2 && test "$b" -eq 2
