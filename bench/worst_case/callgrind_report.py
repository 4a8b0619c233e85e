#!/usr/bin/env python3
"""Instruction counts of every worst-case corpus call, under callgrind (docs/timing.md).

Runs

    valgrind --tool=callgrind --collect-atstart=no --dump-line=no \
        --callgrind-out-file=DIR/cg.out cfik_worst_case --callgrind --csv DIR/calls.csv [ARGS]

(cfik_worst_case makes one dump per solver call, labelled "<arm>/<entry point>/<case>"), reads
each dump's instruction count (its `summary:` line, else `totals:`) and label (`desc: Trigger:
Client Request: <label>`), and prints markdown tables per arm and entry point, the adversarial
corpus, the normal steps and the bound cases separately (corpus.hpp: the case name's prefix
gives the group): count, median, p99, max, max/median, and which case is the max.

Statistics: the median is the true median (the middle value; for an even count the mean of the
two middle values); p99 is the nearest-rank percentile, the ceil(0.99 n)-th smallest of the n
values (a measured value, no interpolation; for n < 100 it is the max).

Exit status: 0 when cfik_worst_case exited 0; 1 when it did not (a contract violation, a crash,
killed by a signal): the tables of the calls it made before it stopped are still printed, and
stderr says they are of a partial corpus; 1 also for a labelled dump without an instruction
count (no `summary:` or `totals:` line), when there are no labelled dumps at all, and when
calls.csv does not show the contract held for every dump: a row whose `contract` is not `ok`, a
dump without a row, or no calls.csv (so --parse-only, which cannot see the exit status, fails
for a run that broke the contract too).

Instruction counts (Ir) are deterministic for a given binary: they do not depend on the load of
the machine, unlike wall-clock times. They are not times: cache misses, branch mispredictions
and the clock are not in them.

Standard library only; works with any python3 >= 3.6.

    bench/worst_case/callgrind_report.py                       # run + report
    bench/worst_case/callgrind_report.py --parse-only --out D  # report existing dumps in D
"""

import argparse
import csv
import glob
import os
import re
import shutil
import subprocess
import sys
import time

TRIGGER = "desc: Trigger: Client Request: "


class DumpError(Exception):
    """A callgrind dump that cannot be counted (the message names the file)."""


def read_dump(path):
    """(label, instructions) of one callgrind dump, or None for a dump not made by a request.
    Raises DumpError for a labelled dump without a `summary:` or `totals:` count."""
    label = None
    summary = None
    totals = None
    with open(path, "r", errors="replace") as f:
        for line in f:
            if line.startswith(TRIGGER):
                label = line[len(TRIGGER):].strip()
            elif line.startswith("summary:"):
                summary = parse_count(path, line)
                break  # the header ends with summary:; totals: (if any) is at the end
    if summary is None:
        with open(path, "r", errors="replace") as f:
            for line in f:
                if line.startswith("totals:"):
                    totals = parse_count(path, line)
    if label is None:
        return None
    count = summary if summary is not None else totals
    if count is None:
        raise DumpError("{}: dump '{}' has no summary: or totals: line (a truncated dump?)".format(path, label))
    return (label, count)


def parse_count(path, line):
    """The first number (Ir) of a `summary:` or `totals:` line."""
    fields = line.split()
    try:
        return int(fields[1])
    except (IndexError, ValueError):
        raise DumpError("{}: malformed line '{}'".format(path, line.strip()))


def dump_number(path):
    m = re.search(r"\.(\d+)$", path)
    return int(m.group(1)) if m else 0


def group_of(case):
    if case.startswith("normal_"):
        return "normal"
    if case.startswith("bound_"):
        return "bound"
    return "adversarial"


def median(values):
    """The true median (mean of the two middle values for an even count); 0 for no values."""
    v = sorted(values)
    n = len(v)
    if n == 0:
        return 0.0
    return float(v[n // 2]) if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def nearest_rank(values, p):
    """Nearest-rank percentile: the ceil(p n)-th smallest of the n values (no interpolation)."""
    v = sorted(values)
    if not v:
        return 0
    k = max(1, int(-(-p * len(v) // 1)))  # ceil(p n)
    return v[min(k, len(v)) - 1]


def describe_status(rc, failure):
    """What an exit status of the measured program means, for a message."""
    if rc < 0:
        return "killed by signal {}".format(-rc)
    if rc == 1:
        return "exit status 1: " + failure
    return "exit status {}".format(rc)


def fmt_int(x):
    return "{:,}".format(int(round(x)))


def run_valgrind(exe, out_dir, extra, failure="a contract violation"):
    """valgrind (callgrind, collection off outside the counted regions) on `exe --callgrind --csv
    DIR/calls.csv EXTRA`, old dumps in DIR removed first. Returns exe's exit status; `failure`
    says what its status 1 means, for the message."""
    if shutil.which("valgrind") is None:
        sys.exit("callgrind_report: valgrind not found")
    for old in glob.glob(os.path.join(out_dir, "cg.out*")):
        os.remove(old)
    cmd = ["valgrind", "--tool=callgrind", "--collect-atstart=no", "--dump-line=no",
           "--callgrind-out-file=" + os.path.join(out_dir, "cg.out"),
           exe, "--callgrind", "--csv", os.path.join(out_dir, "calls.csv")] + extra
    print("$ " + " ".join(cmd), file=sys.stderr)
    t0 = time.time()
    with open(os.path.join(out_dir, "valgrind.log"), "w") as log:
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    print("callgrind run: {:.0f} s, exit status {} (1 = {}, see {})".format(
        time.time() - t0, rc, failure, os.path.join(out_dir, "calls.csv")), file=sys.stderr)
    return rc


def load_calls(out_dir):
    """label -> CSV row of cfik_worst_case (status, iterations, ...), when present."""
    path = os.path.join(out_dir, "calls.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {row["label"]: row for row in csv.DictReader(f)}


def contract_problems(calls, labels, out_dir):
    """What calls.csv (load_calls) says against the contract of the dumped calls `labels`: a list
    of messages, empty when every row's `contract` is `ok` and every dump has a row."""
    if not calls:
        return ["no calls.csv rows in {}: the contract of the {} dumped calls is not known".format(
            out_dir, len(labels))]
    problems = []
    broken = sorted((label, row.get("contract") or "no contract column") for label, row in calls.items()
                    if row.get("contract") != "ok")
    if broken:
        problems.append("{} of the {} calls in calls.csv broke the contract (first: {}: {})".format(
            len(broken), len(calls), broken[0][0], broken[0][1]))
    without_row = sorted(set(labels) - set(calls))
    if without_row:
        problems.append("{} dumps have no row in calls.csv, their contract is not known (first: {})".format(
            len(without_row), without_row[0]))
    return problems


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--exe", default=os.path.join(root, "build", "release", "bench", "cfik_worst_case"))
    ap.add_argument("--out", default=os.path.join(root, "build", "release", "bench", "callgrind"),
                    help="directory of the dumps (cleared before a run)")
    ap.add_argument("--parse-only", action="store_true", help="do not run valgrind; read --out")
    ap.add_argument("--top", type=int, default=5, help="list the N most expensive calls per table")
    ap.add_argument("args", nargs=argparse.REMAINDER, help="-- extra arguments for cfik_worst_case")
    a = ap.parse_args()
    extra = a.args[1:] if a.args[:1] == ["--"] else a.args
    os.makedirs(a.out, exist_ok=True)
    rc = 0
    if not a.parse_only:
        rc = run_valgrind(a.exe, a.out, extra)
    failed = "" if rc == 0 else "callgrind_report: {} {}".format(
        os.path.basename(a.exe), describe_status(rc, "a contract violation"))

    dumps = sorted(glob.glob(os.path.join(a.out, "cg.out.*")), key=dump_number)
    rows = []
    for path in dumps:
        try:
            d = read_dump(path)
        except DumpError as e:
            sys.exit("callgrind_report: {}{}".format(e, "\n" + failed if failed else ""))
        if d is None:
            continue
        label, ir = d
        parts = label.split("/", 2)
        if len(parts) != 3:
            continue
        rows.append((parts[0], parts[1], parts[2], ir))
    if not rows:
        sys.exit("callgrind_report: no labelled dumps in " + a.out + ("\n" + failed if failed else ""))
    calls = load_calls(a.out)
    problems = contract_problems(calls, ["/".join(r[:3]) for r in rows], a.out)

    tables = {}  # (arm, entry, group) -> [(ir, case)]
    for arm, entry, case, ir in rows:
        g = group_of(case)
        tables.setdefault((arm, entry, g), []).append((ir, case))
        if g != "bound":
            tables.setdefault((arm, entry, "all (adversarial + normal)"), []).append((ir, case))

    order = {"adversarial": 0, "normal": 1, "all (adversarial + normal)": 2, "bound": 3}
    keys = sorted(tables, key=lambda k: (k[0], k[1], order.get(k[2], 9)))
    print("Instructions (Ir) per solver call, callgrind, {} calls.\n".format(len(rows)))
    print("| arm | entry | group | count | median | p99 | max | max/median | max case (iterations, status) |")
    print("|---|---|---|---:|---:|---:|---:|---:|---|")
    for k in keys:
        v = tables[k]
        irs = [ir for ir, _ in v]
        med = median(irs)
        top_ir, top_case = max(v)
        info = calls.get("{}/{}/{}".format(k[0], k[1], top_case), {})
        extra_info = " ({}, {})".format(info["iterations"], info["status"]) if info else ""
        ratio = top_ir / med if med > 0 else float("inf")
        print("| {} | {} | {} | {} | {} | {} | {} | {:.2f} | `{}`{} |".format(
            k[0], k[1], k[2], len(irs), fmt_int(med), fmt_int(nearest_rank(irs, 0.99)), fmt_int(top_ir),
            ratio, top_case, extra_info))
    # Per case family (corpus.hpp's `family` column of calls.csv): where the cost comes from.
    if calls:
        fam = {}
        for arm, entry, case, ir in rows:
            info = calls.get("{}/{}/{}".format(arm, entry, case))
            if info is None:
                continue
            fam.setdefault((arm, entry, info["family"]), []).append((ir, case, info))
        print("\nPer case family:\n")
        print("| arm | entry | family | count | median | max | max case (iterations, status) |")
        print("|---|---|---|---:|---:|---:|---|")
        for k in sorted(fam):
            v = fam[k]
            irs = [ir for ir, _, _ in v]
            top_ir, top_case, info = max(v, key=lambda t: t[0])
            print("| {} | {} | {} | {} | {} | {} | `{}` ({}, {}) |".format(
                k[0], k[1], k[2], len(v), fmt_int(median(irs)), fmt_int(top_ir), top_case,
                info["iterations"], info["status"]))
    if a.top > 0:
        print("\nMost expensive calls per arm, entry point and group (Ir, iterations):\n")
        for k in keys:
            if k[2].startswith("all"):
                continue
            v = sorted(tables[k], reverse=True)[: a.top]
            items = []
            for ir, case in v:
                info = calls.get("{}/{}/{}".format(k[0], k[1], case), {})
                it = " {} it".format(info["iterations"]) if info else ""
                items.append("`{}` {}{}".format(case, fmt_int(ir), it))
            print("- {}/{}/{}: {}".format(k[0], k[1], k[2], "; ".join(items)))
    for p in problems:
        print("callgrind_report: " + p, file=sys.stderr)
    if failed:
        print(failed + "; the tables above are of the {} calls it made before it stopped, not of the "
              "whole corpus".format(len(rows)), file=sys.stderr)
    return 1 if failed or problems else 0


if __name__ == "__main__":
    sys.exit(main())
