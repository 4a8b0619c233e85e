#!/usr/bin/python3
"""Interoperability test on vcan0 with peers nobody here wrote: python-can (socketcan) decodes
the bus traffic of a CSP run (RUN_COMMAND: cfik_can_run through scenario A, the control loop
with CFIK on the master + cfik_drive_sim, 7 nodes) independently and checks the CiA 402
sequence; candump -L (can-utils) records the same run to the guest's tmpfs, and
cfik_can_replay --check reads that candump log back and must pass.

usage: interop_vcan.py BUS_CONFIG.yaml OUT_DIR CFIK_CAN_REPLAY -- RUN_COMMAND...
Exit 77 (skipped) when the kernel has no AF_CAN or vcan0 is missing.
"""
import os
import socket
import subprocess
import sys
import time

# Under QEMU's software emulation on a loaded host a 50 Hz cycle often takes longer than its
# period, so the SYNC cadence is loose there; cfik_can_replay's defaults (5 % of the intervals
# outside +-50 % of the median, no gap over 3 periods) are for real-time hosts and are tested
# on constructed logs (can_test_can_log). Inside tools/vcan-vm the cadence is still checked,
# with room for the emulation: half the intervals, gaps up to 10 periods.
VM_CADENCE = ["--sync-tolerance", "0.5", "--max-gap", "10"] if os.environ.get("VCAN_VM_GUEST") else []

import yaml


def skip(why):
    print("SKIP: " + why + "; run inside tools/vcan-vm -- ctest --test-dir build/release -L vcan")
    sys.exit(77)


def main():
    if len(sys.argv) < 6 or sys.argv[4] != "--":
        print(__doc__)
        return 2
    cfg_path, out_dir, replay_bin = sys.argv[1:4]
    run_cmd = sys.argv[5:]
    try:
        s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
        s.bind(("vcan0",))
        s.close()
    except OSError as e:
        skip("no vcan0 here (%s)" % e)
    import can  # python3-can (Debian); imported late: slow under emulation

    cfg = yaml.safe_load(open(cfg_path))
    joints = cfg["joints"]
    nodes = [j["node_id"] for j in joints]
    os.makedirs(out_dir, exist_ok=True)
    log_path = os.path.join(out_dir, "interop_candump.log")
    # candump writes to the guest's tmpfs /tmp (a slow 9p writer lets its socket buffer
    # overflow); the log is copied into OUT_DIR afterwards.
    tmp_log = os.path.join("/tmp", "cfik_interop_candump_%d.log" % os.getpid())
    candump = subprocess.Popen(["candump", "-L", "-r", "16777216", "vcan0"], stdout=open(tmp_log, "w"))
    # candump must be bound before any traffic (vcan-vm.md pitfall 13): wait for its socket fd.
    deadline = time.time() + 60
    while time.time() < deadline:
        fds = os.listdir("/proc/%d/fd" % candump.pid)
        if any(os.readlink("/proc/%d/fd/%s" % (candump.pid, fd)).startswith("socket:") for fd in fds):
            break
        time.sleep(0.05)
    bus = can.Bus(channel="vcan0", interface="socketcan")
    try:  # as root (the VM) beyond rmem_max: SO_RCVBUFFORCE (33); vcan has no flow control
        bus.socket.setsockopt(socket.SOL_SOCKET, 33, 1 << 23)
    except OSError:
        bus.socket.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 21)
    time.sleep(0.5)  # bound sockets register in the kernel at bind(); a short settle only

    t_run = time.time()
    run = subprocess.Popen(run_cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    msgs = []
    while True:
        m = bus.recv(timeout=0.2)
        if m is not None:
            msgs.append(m)
        elif run.poll() is not None:
            break
    while True:  # drain
        m = bus.recv(timeout=1.0)
        if m is None:
            break
        msgs.append(m)
    out = run.stdout.read().decode(errors="replace")
    time.sleep(1.0)
    candump.terminate()
    candump.wait()
    with open(tmp_log) as src, open(log_path, "w") as dst:
        dst.write(src.read())
    os.unlink(tmp_log)
    bus.shutdown()
    print(out[-2000:])
    print("run took %.1f s" % (time.time() - t_run))
    if run.returncode == 77:
        skip("the run found no SocketCAN")
    if run.returncode != 0:
        print("FAIL: the run command failed (%d)" % run.returncode)
        return 1

    errors = []
    started = set()
    cw_seq = {n: [] for n in nodes}
    op_enabled = set()
    syncs = 0
    rpdos_between = []
    count_since_sync = 0
    bad_targets = 0
    for m in msgs:
        cid, d = m.arbitration_id, bytes(m.data)
        if m.is_error_frame or m.is_extended_id:
            continue
        if cid == 0x000 and len(d) == 2 and d[0] == 0x01:
            started.add(d[1])
        elif cid == 0x080:
            syncs += 1
            rpdos_between.append(count_since_sync)
            count_since_sync = 0
        elif 0x201 <= cid <= 0x27F and (cid - 0x200) in nodes and len(d) == 6:
            node = cid - 0x200
            if node not in started:
                errors.append("RPDO to node %d before its NMT start" % node)
            count_since_sync += 1
            cw = int.from_bytes(d[0:2], "little")
            target = int.from_bytes(d[2:6], "little", signed=True)
            if not cw_seq[node] or cw_seq[node][-1] != cw:
                cw_seq[node].append(cw)
            j = joints[nodes.index(node)]
            q = j.get("direction", 1) * (target - j.get("zero_offset_counts", 0)) / j["counts_per_rad"]
            if cw == 0x000F and not (j["min_rad"] - 1e-6 <= q <= j["max_rad"] + 1e-6):
                bad_targets += 1
        elif 0x181 <= cid <= 0x1FF and (cid - 0x180) in nodes and len(d) == 6:
            sw = int.from_bytes(d[0:2], "little")
            if sw & 0x6F == 0x27:
                op_enabled.add(cid - 0x180)
    for n in nodes:
        if n not in started:
            errors.append("no NMT start for node %d" % n)
        seq = cw_seq[n]
        # Enable ladder: shutdown (2) -> switch on (3) -> enable operation (4), in that order.
        want = [0x0006, 0x0007, 0x000F]
        pos = 0
        for cw in seq:
            if pos < 3 and cw == want[pos]:
                pos += 1
        if pos < 3:
            errors.append("node %d: controlwords %s miss the 0x6,0x7,0xF ladder" % (n, [hex(c) for c in seq[:8]]))
        if n not in op_enabled:
            errors.append("node %d never reported operation enabled" % n)
    if syncs < 300:
        errors.append("only %d SYNCs" % syncs)
    # SYNC cadence: every cycle is 7 RPDOs then one SYNC.
    irregular = sum(1 for c in rpdos_between[1:] if c != len(nodes))
    if irregular > 0:
        errors.append("%d SYNC periods without exactly %d RPDOs" % (irregular, len(nodes)))
    if bad_targets:
        errors.append("%d targets outside the joint limits" % bad_targets)
    # candump recorded the same run.
    lines = [l for l in open(log_path) if l.strip()]
    dumped_syncs = sum(1 for l in lines if l.split()[2].startswith("080#"))
    if dumped_syncs != syncs:
        errors.append("candump saw %d SYNCs, python-can %d" % (dumped_syncs, syncs))
    # cfik_can_replay reads candump's log back and checks the same run.
    rep = subprocess.run([replay_bin, log_path, "--check", "--bus-config", cfg_path, "--quiet"] + VM_CADENCE,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    print(rep.stdout.decode(errors="replace")[-2500:])
    if rep.returncode != 0:
        errors.append("cfik_can_replay --check on candump's log exited %d" % rep.returncode)
    print("python-can: %d frames, %d SYNCs, NMT start %s, op enabled %s; candump: %d lines -> %s"
          % (len(msgs), syncs, sorted(started), sorted(op_enabled), len(lines), log_path))
    for e in errors:
        print("FAIL: " + e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
