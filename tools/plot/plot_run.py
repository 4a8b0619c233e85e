#!/usr/bin/env python3
"""Draws the PNG plots of a cfik_run report folder.

usage: plot_run.py DIR

Reads DIR/<arm>.csv, DIR/clearance.csv, DIR/humans.csv (and DIR/no_avoidance/ when present)
and writes DIR/joints_<arm>.png, DIR/clearance.png, DIR/ee_error.png, DIR/top_view.png.
Needs matplotlib (Debian: python3-matplotlib); uses only the standard library otherwise.
"""

import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    cols = {name: [] for name in header}
    for row in body:
        for name, value in zip(header, row):
            cols[name].append(value)
    return header, cols


def floats(values):
    return [float(v) if v not in ("", "null") else float("nan") for v in values]


def arm_files(folder):
    skip = {"clearance.csv", "humans.csv", "static.csv"}  # the arm names cannot be these (scenario loader)
    return sorted(f for f in os.listdir(folder) if f.endswith(".csv") and f not in skip)


def plot_joints(folder, off_folder, arm_csv, humans):
    name = arm_csv[:-4]
    header, cols = read_csv(os.path.join(folder, arm_csv))
    t = floats(cols["t_s"])
    joints = [h for h in header if h.startswith("q") and not h.startswith("q_cmd")]
    n_rows = 2 if humans else 1
    fig, axes = plt.subplots(n_rows, 1, figsize=(10, 4 * n_rows), sharex=True, squeeze=False)
    ax = axes[0][0]
    off_cols = None
    if off_folder and os.path.exists(os.path.join(off_folder, arm_csv)):
        _, off_cols = read_csv(os.path.join(off_folder, arm_csv))
    for i, j in enumerate(joints):
        line, = ax.plot(t, floats(cols[j]), label=j)
        if off_cols:
            ax.plot(floats(off_cols["t_s"]), floats(off_cols[j]), "--", color=line.get_color(), alpha=0.45, linewidth=0.9)
    ax.set_ylabel("joint position (rad)")
    title = f"{name}: joint paths (solid: CFIK on"
    title += ", dashed: CFIK off)" if off_cols else ")"
    ax.set_title(title)
    ax.legend(ncol=len(joints), fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    if humans:
        hx = axes[1][0]
        for human, (ht, x, y, th) in humans.items():
            hx.plot(ht, x, label=f"{human} x_H (m)")
            hx.plot(ht, y, label=f"{human} y_H (m)")
            hx.plot(ht, th, label=f"{human} theta_H (rad)")
        hx.set_ylabel("human placement")
        hx.legend(fontsize=8)
        hx.grid(alpha=0.3)
    axes[-1][0].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, f"joints_{name}.png"), dpi=110)
    plt.close(fig)


def plot_clearance(folder, off_folder):
    header, cols = read_csv(os.path.join(folder, "clearance.csv"))
    t = floats(cols["t_s"])
    off_cols = None
    if off_folder and os.path.exists(os.path.join(off_folder, "clearance.csv")):
        _, off_cols = read_csv(os.path.join(off_folder, "clearance.csv"))
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for pair in header[1:]:
        line, = ax.plot(t, floats(cols[pair]), label=pair)
        if off_cols and pair in off_cols:
            ax.plot(floats(off_cols["t_s"]), floats(off_cols[pair]), "--", color=line.get_color(), alpha=0.6)
    ax.axhline(0.0, color="red", linewidth=1.2, label="contact (0 m)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("clearance (m)")
    ax.set_title("minimum clearance per pair" + (" (solid: CFIK on, dashed: CFIK off)" if off_cols else ""))
    ax.set_ylim(bottom=min(-0.1, ax.get_ylim()[0]), top=min(ax.get_ylim()[1], 1.5))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "clearance.png"), dpi=110)
    plt.close(fig)


def plot_ee_error(folder, arms):
    fig, ax = plt.subplots(figsize=(10, 4))
    for arm_csv in arms:
        _, cols = read_csv(os.path.join(folder, arm_csv))
        ax.plot(floats(cols["t_s"]), floats(cols["ee_error_m"]), label=arm_csv[:-4])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("end-effector position error (m)")
    ax.set_title("tracking error (target path vs actual end-effector)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "ee_error.png"), dpi=110)
    plt.close(fig)


def convex_hull(points):
    """Andrew's monotone chain: the hull of a box's corner footprints, counter-clockwise."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def draw_statics(ax, folder):
    """Tables and other static shapes from static.csv (written by the cell), in grey."""
    path = os.path.join(folder, "static.csv")
    if not os.path.exists(path):
        return
    _, cols = read_csv(path)
    shapes = {}
    for i, name in enumerate(cols["name"]):
        shapes.setdefault((name, cols["kind"][i]), []).append(
            (float(cols["x_m"][i]), float(cols["y_m"][i]), float(cols["r_m"][i])))
    for (name, kind), rows in shapes.items():
        if kind == "box":
            hull = convex_hull([(x, y) for x, y, _ in rows])
            ax.add_patch(Polygon(hull, closed=True, facecolor="0.85", edgecolor="0.4", zorder=0))
            cx = sum(p[0] for p in hull) / len(hull)
            cy = sum(p[1] for p in hull) / len(hull)
            ax.annotate(name, (cx, cy), ha="center", va="center", fontsize=7, color="0.3")
        else:
            for x, y, r in rows:
                ax.add_patch(Circle((x, y), r, facecolor="0.9", edgecolor="0.5", alpha=0.6, zorder=0))
            ax.annotate(name, (rows[0][0], rows[0][1]), fontsize=7, color="0.3")


def plot_top_view(folder, off_folder, arms, humans):
    fig, ax = plt.subplots(figsize=(7, 7))
    draw_statics(ax, folder)
    for arm_csv in arms:
        _, cols = read_csv(os.path.join(folder, arm_csv))
        line, = ax.plot(floats(cols["ee_x"]), floats(cols["ee_y"]), label=f"{arm_csv[:-4]} end-effector")
        ax.plot(floats(cols["target_x"]), floats(cols["target_y"]), ":", color=line.get_color(), label=f"{arm_csv[:-4]} target")
        if off_folder and os.path.exists(os.path.join(off_folder, arm_csv)):
            _, oc = read_csv(os.path.join(off_folder, arm_csv))
            ax.plot(floats(oc["ee_x"]), floats(oc["ee_y"]), "--", color=line.get_color(), alpha=0.4, label=f"{arm_csv[:-4]} (CFIK off)")
    for human, (_, x, y, _) in humans.items():
        ax.plot(x, y, color="black", linewidth=2, label=f"{human} path")
        ax.plot(x[0], y[0], "ko")
        ax.annotate("start", (x[0], y[0]))
    ax.plot(0, 0, "ks", label="torso frame origin")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title("top view of the cell (world frame)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "top_view.png"), dpi=110)
    plt.close(fig)


def read_humans(folder):
    path = os.path.join(folder, "humans.csv")
    humans = {}
    if not os.path.exists(path):
        return humans
    _, cols = read_csv(path)
    for i, h in enumerate(cols["human"]):
        entry = humans.setdefault(h, ([], [], [], []))
        for k, key in enumerate(("t_s", "x_m", "y_m", "theta_rad")):
            entry[k].append(float(cols[key][i]))
    return humans


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    folder = argv[1]
    off_folder = os.path.join(folder, "no_avoidance")
    if not os.path.isdir(off_folder):
        off_folder = None
    arms = arm_files(folder)
    humans = read_humans(folder)
    for arm_csv in arms:
        plot_joints(folder, off_folder, arm_csv, humans)
    plot_clearance(folder, off_folder)
    plot_ee_error(folder, arms)
    plot_top_view(folder, off_folder, arms, humans)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
