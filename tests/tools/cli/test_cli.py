"""cfik_run and cfik_sweep as a user calls them: output files, exit codes, refused folders.

Needs the paths of the two programs in CFIK_RUN and CFIK_SWEEP (ctest sets them). Standard
library only; plots are off (tests/tools/plot covers plot_run.py).
"""

import csv
import json
import os
import subprocess
import tempfile
import unittest

SCENARIO = """name: cli_test
rate_hz: 50
duration_s: 0.2
arms:
  - name: a
    model: iiwa7
    mode: cfik
    avoidance_set: compact
    clearance_set: dense
    start_q: [0, 0.3, 0, -1.2, 0, 0.9, 0]
    path:
      - {t: 0, q: [0, 0.3, 0, -1.2, 0, 0.9, 0]}
static:
  boxes:
    - {name: table, pose: {xyz: [0.8, 0, -0.3]}, half_extents: [0.2, 0.2, 0.1]}
"""


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True, timeout=120)


class CliTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.scenario = os.path.join(self.dir, "s.yaml")
        with open(self.scenario, "w") as f:
            f.write(SCENARIO)
        self.cfik_run = os.environ["CFIK_RUN"]
        self.cfik_sweep = os.environ["CFIK_SWEEP"]

    def tearDown(self):
        self.tmp.cleanup()

    def test_run_writes_the_report_and_drops_a_stale_comparison(self):
        out = os.path.join(self.dir, "report")
        p = run(self.cfik_run, self.scenario, "--out", out, "--no-plots")
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in ("a.csv", "clearance.csv", "static.csv", "humans.csv", "summary.json", "summary.md"):
            self.assertTrue(os.path.isfile(os.path.join(out, name)), name)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        self.assertTrue(summary["avoidance"])
        self.assertIn("no_avoidance", summary)
        self.assertEqual([p["pair"] for p in summary["pairs"]], ["a-table"])
        self.assertTrue(os.path.isfile(os.path.join(out, "no_avoidance", "a.csv")))
        # The same folder again with CFIK off: the earlier CFIK-off comparison must go.
        p = run(self.cfik_run, self.scenario, "--out", out, "--no-plots", "--no-avoidance")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertFalse(os.path.exists(os.path.join(out, "no_avoidance")))
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        self.assertFalse(summary["avoidance"])
        self.assertNotIn("no_avoidance", summary)

    def test_sweep_writes_valid_results(self):
        out = os.path.join(self.dir, "sweep")
        p = run(self.cfik_sweep, self.scenario, "--runs", "3", "--seed", "1", "--out", out, "--threads", "1")
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(summary["runs"], 3)
        self.assertEqual(summary["collisions"], 0)
        with open(os.path.join(out, "runs.csv")) as f:
            rows = f.read().splitlines()
        self.assertEqual(len(rows), 4)
        self.assertTrue(rows[0].startswith("run,redraws,dx_m,"))

    def test_sweep_refuses_a_folder_it_cannot_write(self):
        blocker = os.path.join(self.dir, "afile")
        with open(blocker, "w") as f:
            f.write("x")
        p = run(self.cfik_sweep, self.scenario, "--runs", "1", "--out", os.path.join(blocker, "x"), "--threads", "1")
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("cannot create", p.stderr)

    def test_sweep_refuses_bad_arguments(self):
        # Before, atol / atof / strtoull read "-1" seeds modulo 2^64, "5x" runs as 5, a rate of
        # "nan" or "0" as "the scenario's", and --threads 0 as 1.
        out = os.path.join(self.dir, "bad")
        good = {"--runs": "2", "--seed": "1", "--out": out}
        bad = [
            ("--runs", "0"), ("--runs", "-1"), ("--runs", "5x"), ("--runs", "1000001"), ("--runs", ""),
            ("--seed", "-1"), ("--seed", "1.5"), ("--seed", "18446744073709551616"), ("--seed", "010"),
            ("--rate", "0"), ("--rate", "nan"), ("--rate", "5%"), ("--rate", "10001"), ("--rate", " 50"),
            ("--rate", "010"), ("--rate", "0x10"), ("--rate", "inf"),
            ("--threads", "0"), ("--threads", "abc"), ("--threads", "1025"),
            ("--report-run", "2"), ("--report-run", "-1"), ("--report-run", "1e0"),
            ("--out", ""),
        ]
        for flag, value in bad:
            args = dict(good)
            args[flag] = value
            argv = [self.cfik_sweep, self.scenario]
            for k, v in args.items():
                argv += [k, v]
            p = run(*argv)
            self.assertEqual(p.returncode, 2, f"{flag} {value!r}: {p.stderr}")
            self.assertIn("usage: cfik_sweep", p.stderr, f"{flag} {value!r}")
            self.assertFalse(os.path.exists(out), f"{flag} {value!r} wrote {out}")
        for argv in ([self.scenario, "--runs", "2", "--out", out, "--seed"], [self.scenario, "--runs", "2", "--out", out, "--frobnicate"]):
            p = run(self.cfik_sweep, *argv)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertFalse(os.path.exists(out))
        # The bounds themselves are accepted.
        p = run(self.cfik_sweep, self.scenario, "--runs", "1", "--seed", "18446744073709551615", "--rate", "1",
                "--threads", "1024", "--out", out)
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_report_run_keeps_a_sweeps_results(self):
        out = os.path.join(self.dir, "sweep")
        p = run(self.cfik_sweep, self.scenario, "--runs", "2", "--out", out, "--threads", "1")
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            before = f.read()
        p = run(self.cfik_sweep, self.scenario, "--runs", "2", "--out", out, "--report-run", "1")
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("holds a sweep's results", p.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            self.assertEqual(f.read(), before)
        p = run(self.cfik_sweep, self.scenario, "--runs", "2", "--out", os.path.join(self.dir, "one"), "--report-run", "1")
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(self.dir, "one", "summary.json")) as f:
            self.assertEqual(json.load(f)["arms"], ["a"])


    def test_report_run_reproduces_its_sweep_row(self):
        # Scenario A, cut short, so the person's draw (offset, speed, start, size) matters.
        here = os.path.dirname(os.path.abspath(__file__))
        with open(os.path.join(here, "..", "..", "..", "tools", "scenarios", "paper_a_human.yaml")) as f:
            text = f.read()
        self.assertIn("duration_s: 27", text)
        scenario = os.path.join(self.dir, "a_short.yaml")
        with open(scenario, "w") as f:
            f.write(text.replace("duration_s: 27", "duration_s: 6"))
        sweep = os.path.join(self.dir, "sweep_a")
        p = run(self.cfik_sweep, scenario, "--runs", "3", "--seed", "4", "--rate", "25", "--out", sweep, "--threads", "2")
        self.assertIn(p.returncode, (0, 1), p.stderr)
        with open(os.path.join(sweep, "runs.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 3)
        self.assertEqual(len({r["dx_m"] for r in rows}), 3, "the runs drew the same person")
        for r in rows:
            out = os.path.join(self.dir, "run_" + r["run"])
            p = run(self.cfik_sweep, scenario, "--runs", "3", "--seed", "4", "--rate", "25", "--out", out,
                    "--report-run", r["run"])
            self.assertIn(p.returncode, (0, 1), p.stderr)
            with open(os.path.join(out, "summary.json")) as f:
                one = json.load(f)
            self.assertEqual(one["collisions"], int(r["collisions"]), r)
            self.assertEqual(one["holds"], int(r["holds"]), r)
            self.assertEqual(one["limit_violations"], int(r["limit_violations"]), r)
            self.assertAlmostEqual(one["min_clearance_m"], float(r["min_clearance_m"]), places=5)
            self.assertAlmostEqual(one["max_ee_error_m"], float(r["max_ee_error_m"]), places=5)


if __name__ == "__main__":
    unittest.main()
