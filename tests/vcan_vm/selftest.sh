#!/bin/sh
# tests/vcan_vm/selftest.sh - checks that SocketCAN works where this runs.
#
# Meant to run INSIDE the vcan VM (tools/vcan-vm -- sh tests/vcan_vm/selftest.sh),
# e.g. as a ctest test labelled `vcan`. Checks that the interface exists and is
# up, and that a classic and a CAN FD frame sent with cansend arrive at candump.
# Exits non-zero on any failure, including "no vcan here" (a host without CAN
# must fail this test, not skip it).
#
# Usage: selftest.sh [IFACE]     (default: vcan0)

set -u
IFACE=${1:-vcan0}
PASS=0
FAIL=0

ok()  { PASS=$((PASS + 1)); echo "ok: $*"; }
bad() { FAIL=$((FAIL + 1)); echo "FAIL: $*"; }

finish() {
    echo "$PASS passed, $FAIL failed"
    [ "$FAIL" -eq 0 ] && [ "$PASS" -gt 0 ]
    exit $?
}

for tool in ip candump cansend; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        bad "$tool not found (install can-utils / iproute2)"
        finish
    fi
done

# 1. the interface exists, is a CAN link and is up.
link=$(ip link show "$IFACE" 2>&1) || { bad "no interface $IFACE: $link"; finish; }
case $link in
    *link/can*) ok "$IFACE is a CAN interface" ;;
    *) bad "$IFACE is not a CAN interface: $link" ;;
esac
case $link in
    *"<"*UP*">"*) ok "$IFACE is up" ;;
    *) bad "$IFACE is not up: $link" ;;
esac

# 2. cansend -> candump round trip, classic and FD frames.
tmp=$(mktemp -d) || { bad "mktemp"; finish; }
trap 'rm -rf "$tmp"' EXIT

# Count the receive-list entries on IFACE, so that we can see candump's
# filters being registered (i.e. its socket is bound) before we send.
rcv_entries() {
    cat /proc/net/can/rcvlist_* 2>/dev/null | grep -c "^ *$IFACE " || true
}
before=$(rcv_entries)

# -T: give up after 30 s without frames (slow emulation; pitfall 13).
candump -L -n 2 -T 30000 "$IFACE,123:7FF,124:7FF" >"$tmp/dump" 2>"$tmp/err" &
dump_pid=$!

# Wait until candump is bound: its filters show up in /proc/net/can, or,
# without that file, its process holds a socket. No fixed sleeps.
bound=0
i=0
while [ "$i" -lt 300 ]; do
    if [ -r /proc/net/can/rcvlist_all ]; then
        [ "$(rcv_entries)" -gt "$before" ] && { bound=1; break; }
    else
        for fd in "/proc/$dump_pid/fd/"*; do
            case $(readlink "$fd" 2>/dev/null) in
                socket:*) bound=1 ;;
            esac
        done
        [ "$bound" = 1 ] && { sleep 0.2; break; }
    fi
    kill -0 "$dump_pid" 2>/dev/null || break
    sleep 0.05
    i=$((i + 1))
done
if [ "$bound" = 1 ]; then
    ok "candump bound to $IFACE"
else
    bad "candump did not bind to $IFACE: $(cat "$tmp/err")"
    kill "$dump_pid" 2>/dev/null
    finish
fi

cansend "$IFACE" 123#DEADBEEF || bad "cansend (classic) failed"
cansend "$IFACE" 124##111223344 || bad "cansend (FD) failed"
wait "$dump_pid" || bad "candump exited with $? ($(cat "$tmp/err"))"

if grep -q " $IFACE 123#DEADBEEF\$" "$tmp/dump"; then
    ok "classic frame 123#DEADBEEF received"
else
    bad "classic frame not received; candump printed: $(cat "$tmp/dump")"
fi
# Linux >= 6.0 reports CANFD_FDF (0x04) in the flags of received FD frames:
# compare the payload, not the flags nibble (pitfall 12).
if grep -Eq " $IFACE 124##[0-9A-F]11223344\$" "$tmp/dump"; then
    ok "FD frame 124##.11223344 received"
else
    bad "FD frame not received; candump printed: $(cat "$tmp/dump")"
fi

finish
