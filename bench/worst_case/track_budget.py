#!/usr/bin/env python3
"""What track's iteration budget buys and costs (docs/timing.md, "The iteration budget of track").

For each budget N (SolverParams::track_iterations, default 8; a call runs at most 2 N):

1. cost: runs the worst-case corpus's track calls under callgrind with `cfik_worst_case
   --track-iterations N --filter /track/` (callgrind_report.py does the running and reading) and
   prints, per arm, the median of the normal steps, max / median over corpus + normal steps (the
   issue's figure), and the most expensive call with and without the full-capacity scene;
2. cost over the paper scenarios' own steps (unless --no-scenario-steps): runs each scenario once,
   at its own rate, with every CFIK track call counted (scenario_report.py: cfik_scenario_track
   under callgrind, `--track-iterations N`) and prints per scenario and arm the median, max,
   max / median and the share of calls that spend the whole budget (2 N iterations);
3. outcome (unless --runs 0): runs cfik_sweep on the three paper scenarios with
   `track_iterations: N` added to their `solver:` overrides (copies in --out; the originals are
   not touched) and prints runs with a collision, limit violations (joint position or speed;
   cfik_sweep exits 1 for either), minimum clearance, hold cycles and the end-effector error of
   each sweep.

Instruction counts are deterministic for a given binary; the sweeps are deterministic for a
given seed. Standard library only; works with any python3 >= 3.6.

    bench/worst_case/track_budget.py                      # budgets 1 2 4 8, 40 runs per sweep
    bench/worst_case/track_budget.py --budgets 2 8 --runs 0 --no-scenario-steps
"""

import argparse
import glob
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import callgrind_report as cg  # noqa: E402  (beside this file)
import scenario_report as sr  # noqa: E402

SCENARIOS = ["paper_a_human", "paper_b_dual_arm", "paper_c_three_arms"]
SOLVER_LINE = re.compile(r"^solver:\s*\{(.*)\}\s*$", re.M)


def with_budget(text, n):
    """The scenario text with track_iterations: n in its one-line `solver:` mapping."""
    m = SOLVER_LINE.search(text)
    if m is None:
        if re.search(r"^solver:", text, re.M):
            sys.exit("track_budget: a `solver:` block that is not one line of {...}; edit by hand")
        return text.rstrip("\n") + "\nsolver: {track_iterations: %d}\n" % n
    items = [s.strip() for s in m.group(1).split(",") if s.strip()]
    items = [s for s in items if not s.startswith("track_iterations")] + ["track_iterations: %d" % n]
    return text[: m.start()] + "solver: {" + ", ".join(items) + "}" + text[m.end():]


def cost(exe, out_dir, n):
    """Per arm: (normal median, all median, all max, max case, max without capacity_full, its case)."""
    rc = cg.run_valgrind(exe, out_dir, ["--track-iterations", str(n), "--filter", "/track/"])
    if rc != 0:
        sys.exit("track_budget: cfik_worst_case exit status %d (see %s)" % (rc, out_dir))
    calls = cg.load_calls(out_dir)
    per_arm = {}
    for path in sorted(glob.glob(os.path.join(out_dir, "cg.out.*")), key=cg.dump_number):
        d = cg.read_dump(path)
        if d is None:
            continue
        label, ir = d
        row = calls.get(label)
        if row is None or row["entry"] != "track" or row["group"] == "bound":
            continue
        per_arm.setdefault(row["arm"], []).append((ir, row))
    out = {}
    for arm, v in sorted(per_arm.items()):
        normal = [ir for ir, r in v if r["group"] == "normal"]
        top = max(v, key=lambda t: t[0])
        small = max((t for t in v if t[1]["family"] != "capacity_full"), key=lambda t: t[0])
        out[arm] = (cg.median(normal), cg.median([ir for ir, _ in v]), top, small)
    return out


def describe(t):
    ir, r = t
    return "{} `{}` ({} it, {} obstacle spheres + {} boxes + {} cylinders)".format(
        cg.fmt_int(ir), r["case"], r["iterations"], r["spheres"], r["boxes"], r["cylinders"])


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(root, "build", "release"), help="release build directory")
    ap.add_argument("--out", default=os.path.join(root, "build", "release", "bench", "track_budget"))
    ap.add_argument("--budgets", type=int, nargs="+", default=[1, 2, 4, 8])
    ap.add_argument("--runs", type=int, default=40, help="runs per sweep (0: no sweeps)")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--no-scenario-steps", dest="scenario_steps", action="store_false",
                    help="leave out the callgrind counts of the scenarios' own steps")
    a = ap.parse_args()
    if any(n < 1 or n > 1000 for n in a.budgets) or a.runs < 0:
        sys.exit("track_budget: budgets must be 1..1000 (the scenario loader's range) and runs >= 0")
    exe = os.path.join(a.build, "bench", "cfik_worst_case")
    sweep = os.path.join(a.build, "tools", "cfik_sweep")
    for f in [exe] + ([sweep] if a.runs else []):
        if not os.path.exists(f):
            sys.exit("track_budget: %s not built (cmake --build --preset release)" % f)

    print("Track calls of the worst-case corpus under callgrind (Ir per call).\n")
    print("| track_iterations | arm | normal-step median | max / median (corpus + normal) | most expensive call | "
          "most expensive call without the full-capacity scene | that / normal median |")
    print("|---:|---|---:|---:|---|---|---:|")
    for n in a.budgets:
        d = os.path.join(a.out, "callgrind_t%d" % n)
        os.makedirs(d, exist_ok=True)
        for arm, (normal_med, all_med, top, small) in cost(exe, d, n).items():
            print("| {} | {} | {} | {:.1f} | {} | {} | {:.2f} |".format(
                n, arm, cg.fmt_int(normal_med), top[0] / all_med, describe(top), describe(small),
                small[0] / normal_med))
    sys.stdout.flush()

    if a.scenario_steps:
        steps_exe = os.path.join(a.build, "bench", "cfik_scenario_track")
        if not os.path.exists(steps_exe):
            sys.exit("track_budget: %s not built (cmake --build --preset release)" % steps_exe)
        print("\nTrack calls of the paper scenarios' own steps under callgrind (Ir per call; the scenario's "
              "rate, one run each).\n")
        print("| track_iterations | scenario | arm | calls | median | max | max / median | calls at the whole "
              "budget (2 N iterations) |")
        print("|---:|---|---|---:|---:|---:|---:|---:|")
        for n in a.budgets:
            for name in SCENARIOS:
                d = os.path.join(a.out, "steps_%s_t%d" % (name, n))
                os.makedirs(d, exist_ok=True)
                path = os.path.join(root, "tools", "scenarios", name + ".yaml")
                if sr.run_valgrind(steps_exe, path, d, 0.0, n, -1) != 0:
                    sys.exit("track_budget: cfik_scenario_track failed or did not reproduce a call (see %s)" % d)
                per_arm = {}
                for r in sr.load(d):
                    per_arm.setdefault(r[1], []).append(r)
                for arm, v in sorted(per_arm.items()):
                    irs = [r[3] for r in v]
                    med = cg.median(irs)
                    full = sum(1 for r in v if r[4] and int(r[4]["iterations"]) == 2 * n)
                    print("| {} | {} | {} | {} | {} | {} | {:.2f} | {:.0f}% |".format(
                        n, name, arm, len(v), cg.fmt_int(med), cg.fmt_int(max(irs)), max(irs) / med,
                        100.0 * full / len(v)))
                sys.stdout.flush()
    if a.runs == 0:
        return

    print("\nSweeps of the paper scenarios (cfik_sweep --runs {} --seed {}, scenario rate).\n".format(a.runs, a.seed))
    print("| track_iterations | scenario | runs with a collision | limit violations (all runs) | min clearance (m) | "
          "hold cycles (all runs) | worst EE error per run, p50 / max (m) |")
    print("|---:|---|---:|---:|---:|---:|---|")
    for n in a.budgets:
        for name in SCENARIOS:
            src = os.path.join(root, "tools", "scenarios", name + ".yaml")
            with open(src) as f:
                text = with_budget(f.read(), n)
            yaml_path = os.path.join(a.out, "%s_t%d.yaml" % (name, n))
            with open(yaml_path, "w") as f:
                f.write(text)
            d = os.path.join(a.out, "sweep_%s_t%d" % (name, n))
            # Exit status 1 means a run collided or violated a limit: a result here, not an error.
            rc = subprocess.call([sweep, yaml_path, "--runs", str(a.runs), "--seed", str(a.seed), "--out", d],
                                 stdout=subprocess.DEVNULL)
            summary = os.path.join(d, "summary.json")
            if rc not in (0, 1) or not os.path.exists(summary):
                sys.exit("track_budget: cfik_sweep failed (exit status %d) on %s" % (rc, yaml_path))
            with open(summary) as f:
                s = json.load(f)
            e = s["max_ee_error_m"]
            print("| {} | {} | {} / {} | {} | {:.4f} | {} | {:.3f} / {:.3f} |".format(
                n, name, s["runs_with_collision"], s["runs"], s["limit_violations"], s["min_clearance_m"], s["holds"],
                e["p50"], e["max"]))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
