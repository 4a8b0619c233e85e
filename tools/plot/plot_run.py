#!/usr/bin/env python3
"""Draws the PNG plots of a cfik_run report folder.

usage: plot_run.py DIR

Reads
  DIR/summary.json     the arm names ("arms"), whether the run had CFIK on ("avoidance") and
                       whether the CFIK-off comparison belongs to this run ("no_avoidance")
  DIR/<arm>.csv        per arm named in summary.json
  DIR/clearance.csv    clearance per pair (columns read by position: pair names may repeat)
  DIR/humans.csv       each person's placement (optional)
  DIR/static.csv       top-view outlines of the static obstacles (optional)
  DIR/no_avoidance/<arm>.csv, DIR/no_avoidance/clearance.csv
                       the CFIK-off run, drawn dashed, only when summary.json has "no_avoidance"
                       (a no_avoidance/ folder that summary.json does not list is ignored)
and writes DIR/joints_<arm>.png, DIR/clearance.png, DIR/ee_error.png, DIR/top_view.png.

A missing or unreadable summary.json, or a folder that is not a cfik_run report (e.g. a
cfik_sweep folder: runs.csv and a summary.json without "arms"), is an error: a message on
stderr and exit status 1 (2 for bad arguments). `null` (a non-finite number) in any CSV is
read as NaN; static shapes with a non-finite coordinate are not drawn. The clearance pairs are
drawn in matplotlib's tab20 colours without its reds (red is the "contact (0 m)" line), after
18 pairs the same colours again with markers (solid = this run, dashed = CFIK off).
Needs matplotlib (Debian: python3-matplotlib); uses only the standard library otherwise (the
functions that read the folder and choose titles and files do not import matplotlib).
"""

import csv
import json
import math
import os
import sys

CONTACT_COLOR = "#ff0000"  # the "contact (0 m)" line of the clearance plot

# matplotlib's tab20 without its two reds (#d62728, #ff9896), so no pair looks like the contact
# line: first its 9 dark colours (tab10, the default cycle, minus red), then their 9 light ones.
PAIR_COLORS = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
    "#aec7e8", "#ffbb78", "#98df8a", "#c5b0d5", "#c49c94", "#f7b6d2", "#c7c7c7", "#dbdb8d", "#9edae5",
]
# After the 18 colours, the next pairs reuse them with a marker (solid/dashed stays CFIK on/off).
PAIR_MARKERS = [None, "o", "s", "^", "v", "D", "x", "+"]


class ReportError(Exception):
    """A folder that plot_run cannot plot; the message says why."""


class Table:
    """A CSV file by column position (names may repeat; lookups by name take the first)."""

    def __init__(self, path):
        self.path = path
        try:
            with open(path, newline="") as f:
                rows = list(csv.reader(f))
        except (OSError, UnicodeDecodeError, csv.Error) as e:
            raise ReportError("cannot read {}: {}".format(path, e))
        if not rows:
            raise ReportError("{}: empty file (no header)".format(path))
        self.header = rows[0]
        self.columns = [[] for _ in self.header]
        for row in rows[1:]:
            if not row:
                continue
            for i in range(len(self.header)):
                self.columns[i].append(row[i] if i < len(row) else "")

    def index(self, name):
        try:
            return self.header.index(name)
        except ValueError:
            raise ReportError("{}: no column '{}'".format(self.path, name))

    def col(self, name):
        return self.columns[self.index(name)]

    def floats(self, name_or_index):
        i = name_or_index if isinstance(name_or_index, int) else self.index(name_or_index)
        try:
            return floats(self.columns[i])
        except ValueError as e:
            raise ReportError("{}: column '{}': {}".format(self.path, self.header[i], e))


def to_float(v):
    """float(v), with `null` (how the report writes a non-finite number) and "" as NaN."""
    v = v.strip()
    return float("nan") if v in ("", "null") else float(v)


def floats(values):
    return [to_float(v) for v in values]


def read_summary(folder):
    """summary.json of a cfik_run report, checked: "arms" (a list of names) and "avoidance"."""
    path = os.path.join(folder, "summary.json")
    if not os.path.isfile(path):
        raise ReportError("{}: no summary.json; not a cfik_run report folder".format(folder))
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise ReportError("cannot read {}: {}".format(path, e))
    if not isinstance(summary, dict):
        raise ReportError("{}: not a JSON object".format(path))
    if "arms" not in summary:
        if "runs" in summary:
            raise ReportError("{} is a cfik_sweep summary: {} is not a cfik_run report folder (to plot "
                              "one run of a sweep: cfik_sweep ... --report-run R --out ANOTHER_DIR)".format(path, folder))
        raise ReportError("{}: no \"arms\"; {} is not a cfik_run report folder".format(path, folder))
    arms = summary["arms"]
    if not isinstance(arms, list) or not all(isinstance(a, str) and a and os.path.basename(a) == a
                                             and a not in (".", "..") for a in arms):
        raise ReportError("{}: \"arms\" is not a list of arm names".format(path))
    if not isinstance(summary.get("avoidance"), bool):
        raise ReportError("{}: \"avoidance\" missing or not true/false; not a cfik_run report".format(path))
    return summary


def plan(folder):
    """What to plot, from summary.json: {"arms": [(name, csv path)], "on_label": "CFIK on" or
    "CFIK off", "off_folder": DIR/no_avoidance or None, "clearance": path}. Checks the files exist."""
    summary = read_summary(folder)
    arms = []
    for name in summary["arms"]:
        path = os.path.join(folder, name + ".csv")
        if not os.path.isfile(path):
            raise ReportError("{}: summary.json lists arm '{}' but {} is missing".format(folder, name, path))
        arms.append((name, path))
    clearance = os.path.join(folder, "clearance.csv")
    if not os.path.isfile(clearance):
        raise ReportError("{}: clearance.csv is missing".format(folder))
    off_folder = None
    if isinstance(summary.get("no_avoidance"), dict):
        off_folder = os.path.join(folder, "no_avoidance")
        if not os.path.isdir(off_folder):
            raise ReportError("{}: summary.json has a CFIK-off run but {} is missing".format(folder, off_folder))
    return {"arms": arms, "on_label": "CFIK on" if summary["avoidance"] else "CFIK off",
            "off_folder": off_folder, "clearance": clearance}


def legend_suffix(on_label, with_off):
    return " (solid: {}, dashed: CFIK off)".format(on_label) if with_off else " ({})".format(on_label)


def joints_title(arm, on_label, with_off):
    return "{}: joint paths{}".format(arm, legend_suffix(on_label, with_off))


def clearance_title(on_label, with_off):
    return "minimum clearance per pair" + legend_suffix(on_label, with_off)


def pair_styles(n):
    """n (colour, marker) pairs, all different while n <= 18 * 8, none in the contact line's red."""
    return [(PAIR_COLORS[i % len(PAIR_COLORS)], PAIR_MARKERS[(i // len(PAIR_COLORS)) % len(PAIR_MARKERS)])
            for i in range(n)]


def off_table(off_folder, filename):
    """The CFIK-off run's copy of `filename`, or None (no comparison run, or the file is missing)."""
    if off_folder is None:
        return None
    path = os.path.join(off_folder, filename)
    return Table(path) if os.path.isfile(path) else None


def joint_columns(table):
    """Indices of q1..qn (the true joint positions, not q_cmd)."""
    return [i for i, h in enumerate(table.header) if h.startswith("q") and h[1:].isdigit()]


def read_humans(folder):
    """{person: (t, x, y, theta)} from humans.csv (empty when the file is absent)."""
    path = os.path.join(folder, "humans.csv")
    humans = {}
    if not os.path.exists(path):
        return humans
    table = Table(path)
    names = table.col("human")
    values = [table.floats(key) for key in ("t_s", "x_m", "y_m", "theta_rad")]
    for i, h in enumerate(names):
        entry = humans.setdefault(h, ([], [], [], []))
        for k in range(4):
            entry[k].append(values[k][i])
    return humans


def read_statics(folder):
    """{(name, kind): [(x, y, r)]} from static.csv, rows with a non-finite number left out."""
    path = os.path.join(folder, "static.csv")
    shapes = {}
    if not os.path.exists(path):
        return shapes
    table = Table(path)
    names, kinds = table.col("name"), table.col("kind")
    xs, ys, rs = table.floats("x_m"), table.floats("y_m"), table.floats("r_m")
    for i, name in enumerate(names):
        row = (xs[i], ys[i], rs[i])
        entry = shapes.setdefault((name, kinds[i]), [])
        if all(math.isfinite(v) for v in row):
            entry.append(row)
    return shapes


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


def first_finite(x, y):
    for a, b in zip(x, y):
        if math.isfinite(a) and math.isfinite(b):
            return a, b
    return None


# ---- drawing (matplotlib from here on) -------------------------------------------------------

def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_joints(plt, folder, p, arm, path, humans):
    table = Table(path)
    t = table.floats("t_s")
    joints = joint_columns(table)
    n_rows = 2 if humans else 1
    fig, axes = plt.subplots(n_rows, 1, figsize=(10, 4 * n_rows), sharex=True, squeeze=False)
    ax = axes[0][0]
    off = off_table(p["off_folder"], arm + ".csv")
    for i in joints:
        name = table.header[i]
        line, = ax.plot(t, table.floats(i), label=name)
        if off is not None and name in off.header:
            ax.plot(off.floats("t_s"), off.floats(name), "--", color=line.get_color(), alpha=0.45, linewidth=0.9)
    ax.set_ylabel("joint position (rad)")
    ax.set_title(joints_title(arm, p["on_label"], off is not None))
    if joints:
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
    fig.savefig(os.path.join(folder, f"joints_{arm}.png"), dpi=110)
    plt.close(fig)


def plot_clearance(plt, folder, p):
    table = Table(p["clearance"])
    t = table.floats("t_s")
    off = off_table(p["off_folder"], "clearance.csv")
    if off is not None and off.header != table.header:
        print("plot_run: {}: other pairs than {}; CFIK-off clearance not drawn".format(off.path, table.path),
              file=sys.stderr)
        off = None
    off_t = off.floats("t_s") if off is not None else None
    fig, ax = plt.subplots(figsize=(10, 4.5))
    n = len(table.header) - 1
    markevery = max(1, len(t) // 15)
    for k, (color, marker) in enumerate(pair_styles(n)):
        i = k + 1  # by position: two pairs may share a name
        style = {"color": color, "marker": marker, "markevery": markevery, "markersize": 4}
        ax.plot(t, table.floats(i), label=table.header[i], **style)
        if off is not None:
            ax.plot(off_t, off.floats(i), "--", alpha=0.6, **style)
    ax.axhline(0.0, color=CONTACT_COLOR, linewidth=1.2, label="contact (0 m)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("clearance (m)")
    ax.set_title(clearance_title(p["on_label"], off is not None))
    ax.set_ylim(bottom=min(-0.1, ax.get_ylim()[0]), top=min(ax.get_ylim()[1], 1.5))
    ax.legend(fontsize=8, ncol=1 + n // 12)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "clearance.png"), dpi=110)
    plt.close(fig)


def plot_ee_error(plt, folder, p):
    fig, ax = plt.subplots(figsize=(10, 4))
    for arm, path in p["arms"]:
        table = Table(path)
        ax.plot(table.floats("t_s"), table.floats("ee_error_m"), label=arm)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("end-effector position error (m)")
    ax.set_title("tracking error (target path vs actual end-effector), " + p["on_label"])
    if p["arms"]:
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "ee_error.png"), dpi=110)
    plt.close(fig)


def draw_statics(ax, folder):
    """Tables and other static shapes from static.csv (written by the cell), in grey."""
    from matplotlib.patches import Circle, Polygon

    for (name, kind), rows in read_statics(folder).items():
        if not rows:
            continue
        if kind == "box":
            hull = convex_hull([(x, y) for x, y, _ in rows])
            if len(hull) >= 3:
                ax.add_patch(Polygon(hull, closed=True, facecolor="0.85", edgecolor="0.4", zorder=0))
            cx = sum(q[0] for q in hull) / len(hull)
            cy = sum(q[1] for q in hull) / len(hull)
            ax.annotate(name, (cx, cy), ha="center", va="center", fontsize=7, color="0.3")
        else:
            for x, y, r in rows:
                ax.add_patch(Circle((x, y), r, facecolor="0.9", edgecolor="0.5", alpha=0.6, zorder=0))
            ax.annotate(name, (rows[0][0], rows[0][1]), fontsize=7, color="0.3")


def plot_top_view(plt, folder, p, humans):
    fig, ax = plt.subplots(figsize=(7, 7))
    draw_statics(ax, folder)
    for arm, path in p["arms"]:
        table = Table(path)
        line, = ax.plot(table.floats("ee_x"), table.floats("ee_y"), label=f"{arm} end-effector")
        ax.plot(table.floats("target_x"), table.floats("target_y"), ":", color=line.get_color(), label=f"{arm} target")
        off = off_table(p["off_folder"], arm + ".csv")
        if off is not None:
            ax.plot(off.floats("ee_x"), off.floats("ee_y"), "--", color=line.get_color(), alpha=0.4, label=f"{arm} (CFIK off)")
    for human, (_, x, y, _) in humans.items():
        ax.plot(x, y, color="black", linewidth=2, label=f"{human} path")
        start = first_finite(x, y)
        if start is not None:
            ax.plot(start[0], start[1], "ko")
            ax.annotate("start", start)
    ax.plot(0, 0, "ks", label="torso frame origin")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title("top view of the cell (world frame), " + p["on_label"])
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "top_view.png"), dpi=110)
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    folder = argv[1]
    try:
        if not os.path.isdir(folder):
            raise ReportError("{}: not a folder".format(folder))
        p = plan(folder)
        humans = read_humans(folder)
        read_statics(folder)  # reading errors before any drawing
        try:
            plt = pyplot()
        except ImportError as e:
            raise ReportError("matplotlib is missing ({}); install python3-matplotlib".format(e))
        for arm, path in p["arms"]:
            plot_joints(plt, folder, p, arm, path, humans)
        plot_clearance(plt, folder, p)
        plot_ee_error(plt, folder, p)
        plot_top_view(plt, folder, p, humans)
    except ReportError as e:
        print("plot_run: " + str(e), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
