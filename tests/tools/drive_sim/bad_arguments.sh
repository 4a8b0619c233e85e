#!/bin/sh
# cfik_drive_sim exits 2, with a message naming the argument, for each kind of bad argument; a
# good command line gets past the checks (exit 3 without vcan0, 0 after --duration-s with it).
# usage: bad_arguments.sh BUS_FILE [EMULATOR ARGS...] CFIK_DRIVE_SIM
bus=$1
shift
fails=0
expect() {  # expect WANT NEEDLE ARGS...: exit status WANT, stderr containing NEEDLE
  want=$1 needle=$2
  shift 2
  err=$("$@" 2>&1 >/dev/null)
  rc=$?
  case $want in
    2) ok=$([ "$rc" -eq 2 ] && echo yes) ;;
    *) ok=$([ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] && echo yes) ;;
  esac
  if [ "$ok" = yes ] && { [ -z "$needle" ] || printf '%s' "$err" | grep -qF -- "$needle"; }; then
    echo "ok   rc $rc: $*"
  else
    echo "FAIL rc $rc (want $want, message with '$needle'): $*"
    echo "     $err" | head -2
    fails=$((fails + 1))
  fi
}
expect 2 "--nodes" "$@" --nodes nan
expect 2 "--nodes" "$@" --nodes 1e10
expect 2 "--nodes" "$@" --nodes 2147483647-2147483647
expect 2 "--nodes" "$@" --nodes 1-100000000
expect 2 "given twice" "$@" --nodes 1,1
expect 2 "--nodes" "$@" --nodes 1.9
expect 2 "--lag-ms" "$@" --nodes 1 --lag-ms -5
expect 2 "--lag-ms" "$@" --nodes 1 --lag-ms nan
expect 2 "--lag-ms" "$@" --nodes 1 --lag-ms inf
expect 2 "--initial-counts" "$@" --nodes 1 --initial-counts 1e10
expect 2 "--initial-counts" "$@" --nodes 1 --initial-counts nan
expect 2 "--heartbeat-ms" "$@" --nodes 1 --heartbeat-ms 1e12
expect 2 "--heartbeat-ms" "$@" --nodes 1 --heartbeat-ms inf
expect 2 "--interpolation-period-us" "$@" --nodes 1 --interpolation-period-us 1e20
expect 2 "--initial-rad" "$@" --bus-config "$bus" --initial-rad 0,0,nan,0,0,0,0
expect 2 "--fault" "$@" --nodes 1-3 --fault 3:silent@0
expect 2 "--fault" "$@" --nodes 1-3 --fault 3:silent@-1
expect 2 "--fault" "$@" --nodes 1-8 --fault 010:silent@5
expect 2 "--fault" "$@" --nodes 1-3 --fault 3:drive_fault:0x12345@5
expect 2 "not on the bus" "$@" --nodes 1-3 --fault 9:silent@5
expect 2 "--fault" "$@" --nodes 1-3 --fault 3:garbage:4000000000@5
expect 0 "" "$@" --nodes 1-3 --duration-s 0.2 --fault 3:garbage:1000@5 --fault 0:drive_fault:0xFFFF@1
expect 0 "" "$@" --bus-config "$bus" --initial-rad -0.3,-0.9,1.1,1.8,-0.6,1.1,0.5 --fault 3:drive_fault@200 --duration-s 0.2
echo "$fails failure(s)"
test "$fails" -eq 0
