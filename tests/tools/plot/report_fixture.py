"""Small synthetic cfik_run report folders (tools/cell/src/report.cpp's layout) for the tests."""

import json
import os

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
PLOT_RUN = os.path.join(REPO, "tools", "plot", "plot_run.py")
BENCH = os.path.join(REPO, "bench", "worst_case")

ARM_HEADER = ("t_s,q1,q2,q_cmd1,q_cmd2,ee_error_m,ee_rot_error_rad,status,iterations,step_us,max_psi,"
              "target_x,target_y,target_z,ee_x,ee_y,ee_z")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def arm_csv(rows=4, offset=0.0):
    lines = [ARM_HEADER]
    for k in range(rows):
        t = 0.01 * k
        q1, q2 = 0.1 * k + offset, -0.05 * k
        lines.append("{:.4f},{},{},{},{},0.001,0.0001,ok,3,12.5,0.2,0.5,{},0.3,0.5,{},0.3".format(
            t, q1, q2, q1, q2, -0.2 + 0.01 * k, -0.2 + 0.011 * k))
    lines.append("{:.4f},null,null,null,null,null,null,hold,0,null,null,0.5,null,0.3,null,null,null".format(0.01 * rows))
    return "\n".join(lines) + "\n"


def clearance_csv(pairs, rows=5):
    lines = ["t_s," + ",".join(pairs)]
    for k in range(rows):
        vals = ["null" if (k == 2 and i == 0) else "{:.4f}".format(0.1 * (i + 1) - 0.02 * k) for i in range(len(pairs))]
        lines.append("{:.4f},".format(0.01 * k) + ",".join(vals))
    return "\n".join(lines) + "\n"


STATIC_CSV = """name,kind,x_m,y_m,r_m
table,box,0.4,-0.6,0
table,box,0.8,-0.6,0
table,box,0.8,-0.2,0
table,box,0.4,-0.2,0
table,box,null,-0.2,0
post,cylinder,1.0,0.5,0.1
post,cylinder,null,null,null
torso,sphere,0,0,0.2
"""

HUMANS_CSV = """t_s,human,x_m,y_m,theta_rad
0.0000,person,null,null,null
0.0100,person,2.0,0.1,3.14
0.0200,person,1.9,0.1,3.14
0.0300,person,1.8,null,3.14
"""


def without_nulls(text):
    return "\n".join(line for line in text.split("\n") if "null" not in line)


def make_report(root, avoidance=True, with_off=False, stale_off=False, arms=("left",),
                pairs=("left-person", "left-table"), nulls=True, extra_files=None):
    """A cfik_run-style folder in root. with_off: summary.json has "no_avoidance" and
    no_avoidance/ holds its traces. stale_off: a no_avoidance/ folder summary.json does not list,
    with traces that cannot be plotted (so using it fails). nulls: static.csv and humans.csv
    hold `null`s (else those rows are left out)."""
    os.makedirs(root, exist_ok=True)
    for i, arm in enumerate(arms):
        write(os.path.join(root, arm + ".csv"), arm_csv(offset=0.1 * i))
    write(os.path.join(root, "clearance.csv"), clearance_csv(pairs))
    write(os.path.join(root, "static.csv"), STATIC_CSV if nulls else without_nulls(STATIC_CSV))
    write(os.path.join(root, "humans.csv"), HUMANS_CSV if nulls else without_nulls(HUMANS_CSV))
    metrics = {"avoidance": avoidance, "collisions": 0, "limit_violations": 0, "min_clearance_m": None,
               "pairs": [{"pair": p, "min_clearance_m": 0.01} for p in pairs]}
    summary = {"scenario": "synthetic", "rate_hz": 100, "duration_s": 0.05, "arms": list(arms)}
    summary.update(metrics)
    if with_off:
        off = dict(metrics, avoidance=False)
        summary["no_avoidance"] = off
        for arm in arms:
            write(os.path.join(root, "no_avoidance", arm + ".csv"), arm_csv(offset=0.3))
        write(os.path.join(root, "no_avoidance", "clearance.csv"), clearance_csv(pairs))
    if stale_off:
        for arm in arms:  # an older layout: no q columns, so plotting it raises
            write(os.path.join(root, "no_avoidance", arm + ".csv"), "time\n0\n")
        write(os.path.join(root, "no_avoidance", "clearance.csv"), "time\n0\n")
    summary["notes"] = []
    write(os.path.join(root, "summary.json"), json.dumps(summary, indent=2))
    for name, text in (extra_files or {}).items():
        write(os.path.join(root, name), text)
    return root


def make_sweep(root):
    """What cfik_sweep --out DIR writes: runs.csv and a summary.json with "runs"."""
    write(os.path.join(root, "runs.csv"), "run,seed,collisions,min_clearance_m\n0,1,0,0.05\n1,1,0,null\n")
    write(os.path.join(root, "summary.json"), json.dumps({"runs": 2, "collisions": 0, "colliding_runs": []}))
    return root
