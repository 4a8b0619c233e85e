#!/usr/bin/python3
"""vcan test: cfik_can_run drives scenario A (shortened) with the control loop and CFIK on the
CSP master over vcan0 against cfik_drive_sim, then this checks its report: no collision, no
limit violation, the commanded-vs-actual trace with the one-cycle lag (the drives follow without
a lag here, --sim-lag-ms 0, so the TPDO of cycle k+1 carries exactly the target of cycle k), and
cfik_can_replay --check passes on the run's own bus.log.

usage: can_run_vcan.py CFIK_CAN_RUN CFIK_CAN_REPLAY SCENARIO BUS_CONFIG OUT_DIR
Exit 77 (skipped) when cfik_can_run finds no SocketCAN (no AF_CAN, or no vcan0).
"""
import csv
import json
import os
import subprocess
import sys
import time

# Under QEMU's software emulation on a loaded host a 50 Hz cycle often takes longer than its
# period, so the SYNC cadence is loose there; cfik_can_replay's defaults (5 % of the intervals
# outside +-50 % of the median, no gap over 3 periods) are for real-time hosts and are tested
# on constructed logs (can_test_can_log). Inside tools/vcan-vm the cadence is still checked,
# with room for the emulation: half the intervals, gaps up to 10 periods.
VM_CADENCE = ["--sync-tolerance", "0.5", "--max-gap", "10"] if os.environ.get("VCAN_VM_GUEST") else []


def limit_violations(trace, bus_path, dt):
    """(violations within one encoder count, [(t, joint, what)] beyond) per the cell's rule
    (tools/cell/include/cfik_cell/limit_check.hpp): per cycle and joint, the position outside a
    limit, a motion beyond v_max dt, the command outside a limit, or a command of a cycle that
    does not hold beyond v_max dt from the position; one count of the encoder allowed on each."""
    import yaml  # python3-yaml (Debian)
    joints = yaml.safe_load(open(bus_path))["joints"]
    vmax = [j["max_velocity_rad_s"] for j in joints]
    lo, hi, cpr = [j["min_rad"] for j in joints], [j["max_rad"] for j in joints], [j["counts_per_rad"] for j in joints]
    rows = list(csv.DictReader(open(trace)))
    n = len(joints)
    sub, beyond = 0, []
    prev = None
    for r in rows:
        q = [float(r["q%d" % (j + 1)]) for j in range(n)]
        c = [float(r["q_cmd%d" % (j + 1)]) for j in range(n)]
        hold = r["status"] in ("hold", "invalid_input")
        for j in range(n):
            def out_of_limits(x):
                return x < lo[j] - 1e-9 - 0.5 / cpr[j] or x > hi[j] + 1e-9 + 0.5 / cpr[j]
            step = vmax[j] * dt * (1 + 1e-9) + 1e-12
            excess = abs(q[j] - prev[j]) - step if prev else -1.0
            command_excess = -1.0 if hold else abs(c[j] - q[j]) - step
            if out_of_limits(q[j]):
                beyond.append((r["t_s"], j + 1, "outside the limits"))
            elif out_of_limits(c[j]):
                beyond.append((r["t_s"], j + 1, "commanded outside the limits"))
            elif excess * cpr[j] > 1.0:
                beyond.append((r["t_s"], j + 1, round(excess * cpr[j], 2)))
            elif command_excess * cpr[j] > 1.0:
                beyond.append((r["t_s"], j + 1, "commanded %.2f counts beyond v_max dt" % (command_excess * cpr[j])))
            elif excess > 0:
                sub += 1
        prev = q
    return sub, beyond


def main():
    can_run, replay, scenario, bus, out = sys.argv[1:6]
    t0 = time.time()
    cmd = [can_run, scenario, "--bus-config", bus, "--interface", "vcan0", "--out", out,
           "--duration", "6", "--rate", "50", "--no-plots", "--sim-lag-ms", "0"]
    print("$ " + " ".join(cmd), flush=True)
    run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    text = run.stdout.decode(errors="replace")
    print(text[-3000:])
    if run.returncode == 77:
        print("SKIP: no vcan0 here; run inside tools/vcan-vm -- ctest --test-dir build/release -L vcan")
        return 77
    errors = []
    print("cfik_can_run took %.1f s" % (time.time() - t0))
    summary = json.load(open(os.path.join(out, "summary.json")))
    if summary.get("collisions") != 0:
        errors.append("collisions: %s" % summary.get("collisions"))
    # Positions on the bus are whole encoder counts, so a command exactly at the velocity limit
    # reads back up to one count faster. The cell allows one count (cfik_can_run gives it the
    # bus's resolution); recount independently from the trace with the same allowance.
    sub_count, beyond = limit_violations(os.path.join(out, "right.csv"), bus, 1.0 / 50)
    print("limit violations: summary %s; from the trace %d within one encoder count (quantization), %d beyond"
          % (summary.get("limit_violations"), sub_count, len(beyond)))
    if beyond:
        errors.append("limit violations beyond one encoder count: %s" % beyond[:5])
    if summary.get("limit_violations") != len(beyond):
        errors.append("the summary's %s limit violations differ from the trace's %d beyond one count"
                      % (summary.get("limit_violations"), len(beyond)))
    if run.returncode != 0:
        errors.append("cfik_can_run exited %d" % run.returncode)
    for f in ("summary.md", "clearance.csv", "bus.log", "bus_summary.json"):
        if not os.path.exists(os.path.join(out, f)):
            errors.append("missing " + f)
    bus_summary = json.load(open(os.path.join(out, "bus_summary.json")))
    print("bus_summary: " + json.dumps(bus_summary))

    rows = list(csv.DictReader(open(os.path.join(out, "commanded_vs_actual.csv"))))
    n = sum(1 for k in rows[0] if k.startswith("actual")) if rows else 0
    if n != 7:
        errors.append("commanded_vs_actual.csv has %d joints, want 7" % n)
    if len(rows) < 301:
        errors.append("only %d cycles in commanded_vs_actual.csv (want 301)" % len(rows))
    ok = [r["read"] == "ok" for r in rows]
    if sum(ok) < 0.8 * len(rows):
        errors.append("only %d of %d cycles read ok" % (sum(ok), len(rows)))

    def vec(r, name):
        return [float(r["%s%d" % (name, j + 1)]) for j in range(n)]

    one_count = 1.0 / 20860.75 * 1.5  # the coarsest joint's count, with rounding on both sides
    pairs = exact = moving = 0
    err0 = err1 = 0.0
    for k in range(len(rows) - 1):
        if not (ok[k] and ok[k + 1]) or rows[k]["q_cmd1"] == "":
            continue
        tgt, a0, a1 = vec(rows[k], "target"), vec(rows[k], "actual"), vec(rows[k + 1], "actual")
        e1 = max(abs(x - y) for x, y in zip(a1, tgt))
        e0 = max(abs(x - y) for x, y in zip(a0, tgt))
        pairs += 1
        exact += e1 <= one_count
        if e0 > 1e-3:  # the arm moves this cycle: zero lag would show
            moving += 1
            err0 += e0
            err1 += e1
    print("lag check: %d ok pairs, %d with actual(k+1) == target(k) to one count, %d moving "
          "(mean max error: lag 0 %.5f rad, lag 1 %.5f rad)"
          % (pairs, exact, moving, err0 / max(moving, 1), err1 / max(moving, 1)))
    if pairs < 200 or exact < 0.9 * pairs:
        errors.append("one-cycle lag: only %d of %d ok pairs have actual(k+1) == target(k)" % (exact, pairs))
    if moving < 20 or err1 > 0.2 * err0:
        errors.append("the trace does not show the one-cycle lag (moving %d, lag-0 %.4f vs lag-1 %.4f)"
                      % (moving, err0, err1))
    if bus_summary.get("lag_cycles") != 1:
        errors.append("bus_summary.json: lag_cycles %s, want 1" % bus_summary.get("lag_cycles"))

    rep = subprocess.run([replay, os.path.join(out, "bus.log"), "--check", "--bus-config", bus, "--quiet"] + VM_CADENCE,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    print(rep.stdout.decode(errors="replace")[-2500:])
    if rep.returncode != 0:
        errors.append("cfik_can_replay --check on bus.log exited %d" % rep.returncode)
    for e in errors:
        print("FAIL: " + e)
    print("total %.1f s" % (time.time() - t0))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
