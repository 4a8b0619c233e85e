#!/usr/bin/env python3
"""Instruction counts of every CFIK track call of the paper's scenarios, under callgrind.

For each scenario (default: the three paper_*.yaml of tools/scenarios), runs

    valgrind --tool=callgrind --collect-atstart=no --dump-line=no \
        --callgrind-out-file=OUT/<scenario>/cg.out \
        cfik_scenario_track --callgrind --csv OUT/<scenario>/calls.csv SCENARIO [--rate HZ] \
        [--track-iterations N] [--fallback-iterations M]

(callgrind_report.run_valgrind; one dump per track call, labelled "<scenario>/<arm>/<cycle>";
each call is the control loop's own call run again on its own, and calls.csv says it reproduced
the loop's result), then prints
markdown tables: per scenario and arm, and per arm model over all scenarios, the count, median,
p99, max and max/median of Ir per call, and how the calls split by iterations.
The scenario steps are the "normal scenario steps" of docs/timing.md ("The paper's scenarios").

Statistics (callgrind_report.median, .nearest_rank): the median is the true median (for an even
count the mean of the two middle values); p99 is the nearest-rank percentile, the
ceil(0.99 n)-th smallest of the n values (no interpolation; for n < 100 it is the max).

A scenario without CFIK track calls (no CFIK arm: cfik_scenario_track exited 0 and wrote a
calls.csv without rows and no dump) is listed as such ("No CFIK track calls counted") and the
other scenarios are reported. Exit status 1 for a real failure only: cfik_scenario_track
exiting non-zero (a call not reproduced, a bad scenario, a crash), a row of calls.csv whose
`reproduced` is not 1 (every row, with a dump or not), a dump without an instruction count,
calls in calls.csv without dumps, dumps without a row in calls.csv (their `reproduced` is
unknown), or, with --parse-only, a scenario folder without calls.csv (never measured); the
tables of what was measured are printed all the same. 0 otherwise, also when some or all
scenarios have no CFIK calls.

Standard library only; works with any python3 >= 3.6.

    bench/worst_case/scenario_report.py                  # the three paper scenarios at their 100 Hz
    bench/worst_case/scenario_report.py --rate 1000      # at the controller's 1 kHz (10x the calls)
    bench/worst_case/scenario_report.py --track-iterations 2 --out DIR   # at another budget
    bench/worst_case/scenario_report.py --parse-only     # tables again from the saved dumps
"""

import argparse
import csv
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import callgrind_report as cg  # noqa: E402  (beside this file)

PAPER = ["paper_a_human", "paper_b_dual_arm", "paper_c_three_arms"]
FAILURE = "a call not reproduced"  # what cfik_scenario_track's exit status 1 means


def run_valgrind(exe, scenario_path, out_dir, rate, track_iterations, fallback_iterations):
    """callgrind_report.run_valgrind on cfik_scenario_track for one scenario."""
    extra = [scenario_path]
    if rate:
        extra += ["--rate", "{:g}".format(rate)]
    if track_iterations:
        extra += ["--track-iterations", str(track_iterations)]
    if fallback_iterations >= 0:
        extra += ["--fallback-iterations", str(fallback_iterations)]
    return cg.run_valgrind(exe, out_dir, extra, failure=FAILURE)


def read_calls(out_dir):
    """label -> row of OUT/<scenario>/calls.csv, or None when there is no calls.csv."""
    path = os.path.join(out_dir, "calls.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return {row["label"]: row for row in csv.DictReader(f)}


def load(out_dir):
    """[(scenario, arm, cycle, ir, csv row, label)] of one scenario's dumps (the row {} when
    calls.csv has none for the label; callgrind_report.DumpError for a dump without an
    instruction count)."""
    calls = read_calls(out_dir) or {}
    rows = []
    for dump in sorted(glob.glob(os.path.join(out_dir, "cg.out.*")), key=cg.dump_number):
        d = cg.read_dump(dump)
        if d is None:
            continue
        label, ir = d
        parts = label.split("/")
        if len(parts) != 3:
            continue
        rows.append((parts[0], parts[1], int(parts[2]), ir, calls.get(label, {}), label))
    return rows


def check_calls(name, out_dir, rows):
    """calls.csv against the dumps `rows` (load) of one scenario: every row reproduced, every row
    with a dump, every dump with a row. Prints what is wrong; True when nothing is."""
    calls = read_calls(out_dir)
    ok = True
    if calls is None:
        print("scenario_report: {}: {} dumps but no calls.csv in {}: not known to be reproduced".format(
            name, len(rows), out_dir), file=sys.stderr)
        return False
    dumped = {r[5] for r in rows}
    without_dump = sorted(set(calls) - dumped)
    if without_dump:
        print("scenario_report: {}: {} of the {} calls in calls.csv have no dump (first: {})".format(
            name, len(without_dump), len(calls), without_dump[0]), file=sys.stderr)
        ok = False
    without_row = sorted(dumped - set(calls))
    if without_row:
        print("scenario_report: {}: {} dumps have no row in calls.csv, not known to be reproduced "
              "(first: {})".format(name, len(without_row), without_row[0]), file=sys.stderr)
        ok = False
    not_reproduced = sorted(label for label, row in calls.items() if row.get("reproduced") != "1")
    if not_reproduced:
        print("scenario_report: {} calls of {} did not reproduce the loop's call (first: {})".format(
            len(not_reproduced), name, not_reproduced[0]), file=sys.stderr)
        ok = False
    return ok


CLASSES = ("0-2", "3-8", "9-16")


def iterations_class(it):
    it = int(it)
    if it <= 2:
        return "0-2"
    if it <= 8:
        return "3-8"
    return "9-16"


def table(title, groups):
    print("\n" + title + "\n")
    print("| scenario | arm | calls | median | p99 | max | max/median | max call (iterations, status) "
          "| calls at 0-2 / 3-8 / 9-16 iterations | median Ir at 0-2 / 3-8 / 9-16 |")
    print("|---|---|---:|---:|---:|---:|---:|---|---|---|")
    for key in sorted(groups):
        v = groups[key]
        irs = [r[3] for r in v]
        med = cg.median(irs)
        top = max(v, key=lambda r: r[3])
        info = top[4]
        by = {k: [] for k in CLASSES}
        for r in v:
            if r[4]:
                by[iterations_class(r[4]["iterations"])].append(r[3])
        counts = " / ".join(str(len(by[k])) for k in CLASSES)
        meds = " / ".join(cg.fmt_int(cg.median(by[k])) if by[k] else "-" for k in CLASSES)
        where = "`{}/{}` ({}, {})".format(top[0], top[2], info.get("iterations", "?"), info.get("status", "?"))
        print("| {} | {} | {} | {} | {} | {} | {:.2f} | {} | {} | {} |".format(
            key[0], key[1], len(v), cg.fmt_int(med), cg.fmt_int(cg.nearest_rank(irs, 0.99)), cg.fmt_int(top[3]),
            top[3] / med if med > 0 else float("inf"), where, counts, meds))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--exe", default=os.path.join(root, "build", "release", "bench", "cfik_scenario_track"))
    ap.add_argument("--out", default=os.path.join(root, "build", "release", "bench", "callgrind_scenarios"),
                    help="directory of the dumps, one folder per scenario (cleared before a run)")
    ap.add_argument("--rate", type=float, default=0.0, help="control rate (Hz); default: the scenario's own")
    ap.add_argument("--track-iterations", type=int, default=0,
                    help="the budget of both track passes of every CFIK arm; default: the scenario's own")
    ap.add_argument("--fallback-iterations", type=int, default=-1,
                    help="then the second pass's budget alone (SolverParams::track_fallback_iterations)")
    ap.add_argument("--parse-only", action="store_true", help="do not run valgrind; read --out")
    ap.add_argument("scenarios", nargs="*", help="scenario names in tools/scenarios or paths (default: the paper's)")
    a = ap.parse_args()
    names = a.scenarios or PAPER
    failed = False
    all_rows = []
    no_calls = []
    for name in names:
        path = name if name.endswith(".yaml") else os.path.join(root, "tools", "scenarios", name + ".yaml")
        out_dir = os.path.join(a.out, os.path.splitext(os.path.basename(path))[0])
        os.makedirs(out_dir, exist_ok=True)
        rc = 0
        if not a.parse_only:
            rc = run_valgrind(a.exe, path, out_dir, a.rate, a.track_iterations, a.fallback_iterations)
            if rc != 0:
                print("scenario_report: {}: {} {}".format(name, os.path.basename(a.exe), cg.describe_status(rc, FAILURE)),
                      file=sys.stderr)
                failed = True
        try:
            rows = load(out_dir)
        except cg.DumpError as e:
            print("scenario_report: {}: {}".format(name, e), file=sys.stderr)
            failed = True
            continue
        if not rows:
            calls = read_calls(out_dir)
            if rc != 0:
                print("scenario_report: {}: no labelled dumps in {}".format(name, out_dir), file=sys.stderr)
            elif calls is None:
                print("scenario_report: {}: not measured (no calls.csv in {})".format(name, out_dir), file=sys.stderr)
                failed = True
            elif calls:
                print("scenario_report: {}: calls.csv lists {} calls but {} has no labelled dumps".format(
                    name, len(calls), out_dir), file=sys.stderr)
                failed = True
            else:  # a scenario without CFIK arms: nothing to count, not a failure
                print("scenario_report: {}: no CFIK track calls".format(name), file=sys.stderr)
                no_calls.append(name)
            continue
        if not check_calls(name, out_dir, rows):
            failed = True
        all_rows += rows
    rate = {r[4].get("rate_hz") for r in all_rows if r[4]}
    print("Instructions (Ir) per CFIK track call, callgrind, {} calls; control rate {} Hz.".format(
        len(all_rows), ", ".join(sorted(rate)) or "-"))
    if no_calls:
        print("\nNo CFIK track calls counted: {}.".format(", ".join(no_calls)))
    if not all_rows:
        return 1 if failed else 0
    per_arm = {}
    for r in all_rows:
        per_arm.setdefault((r[0], r[1]), []).append(r)
    table("Per scenario and arm:", per_arm)
    pooled = {}
    for r in all_rows:
        pooled.setdefault(("all", r[1]), []).append(r)
    table("Per arm over all the scenarios given:", pooled)
    if failed:
        print("scenario_report: failed (see above); the tables are of what was measured", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
