"""bench/worst_case/callgrind_report.py, scenario_report.py and track_budget.py on synthetic
callgrind dumps, a stand-in `valgrind` and a stand-in `cfik_sweep` (no valgrind, no cfik binary
needed). Standard library only."""

import importlib.util
import os
import stat
import subprocess
import sys
import tempfile
import textwrap
import unittest

from report_fixture import BENCH, write

CALLGRIND_REPORT = os.path.join(BENCH, "callgrind_report.py")
SCENARIO_REPORT = os.path.join(BENCH, "scenario_report.py")
TRACK_BUDGET = os.path.join(BENCH, "track_budget.py")
CALLS_HEADER = "label,scenario,rate_hz,arm,cycle,status,iterations,pairs_in_region,reproduced\n"
# cfik_worst_case's calls.csv (bench/worst_case/worst_case_main.cpp).
CORPUS_HEADER = ("label,arm,entry,case,family,group,status,iterations,restarts,pos_err_m,max_psi,pairs_in_region,"
                 "spheres,boxes,cylinders,host_ns,contract\n")


def corpus_row(arm, entry, case, family="reachable", group="adversarial", iterations=3, contract="ok"):
    """One row of cfik_worst_case's calls.csv."""
    return "{0}/{1}/{2},{0},{1},{2},{3},{4},converged,{5},0,1.000e-06,0.000e+00,0,5,1,1,1234,{6}\n".format(
        arm, entry, case, family, group, iterations, contract)


def dump(label, ir, totals=True):
    """One callgrind dump, as `--dump-line=no` writes it; without the count lines if not totals."""
    head = "version: 1\ncreator: callgrind-3.19.0\npid: 1\ncmd: x\npart: 1\n\ndesc: I1 cache:\n"
    head += "desc: Trigger: Client Request: {}\n\npositions: line\nevents: Ir\n".format(label)
    if not totals:
        return head + "\nfn=(1) f\n0 {}\n".format(ir)
    return head + "summary: {0}\n\nfn=(1) f\n0 {0}\n\ntotals: {0}\n".format(ir)


def run(script, args, path_prefix=None):
    env = dict(os.environ)
    if path_prefix:
        env["PATH"] = path_prefix + os.pathsep + env.get("PATH", "")
    return subprocess.run([sys.executable, script] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=60, env=env)


class Base(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.out = os.path.join(self.tmp.name, "out")

    def fake_valgrind(self, status, label="iiwa7/track/adv_1"):
        """A `valgrind` that writes one labelled dump next to --callgrind-out-file and exits `status`."""
        bindir = os.path.join(self.tmp.name, "bin")
        path = os.path.join(bindir, "valgrind")
        write(path, "#!{}\n".format(sys.executable) + textwrap.dedent("""\
            import sys
            out = [a.split("=", 1)[1] for a in sys.argv if a.startswith("--callgrind-out-file=")][0]
            with open(out + ".1", "w") as f:
                f.write({dump!r})
            sys.exit({status})
            """).format(dump=dump(label, 1000), status=status))
        os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
        return bindir


class CallgrindReport(Base):
    def test_failing_program_gives_nonzero_exit_and_still_prints(self):
        r = run(CALLGRIND_REPORT, ["--exe", "/bin/true", "--out", self.out], self.fake_valgrind(1))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("| iiwa7 | track | adversarial | 1 |", r.stdout)  # what was measured
        self.assertIn("contract violation", r.stderr)
        self.assertIn("not of the whole corpus", r.stderr)
        self.assertNotIn("Traceback", r.stderr)

    def test_crashed_program(self):
        r = run(CALLGRIND_REPORT, ["--exe", "/bin/true", "--out", self.out], self.fake_valgrind(139))
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("exit status 139", r.stderr)

    def test_dump_without_totals_is_an_error(self):
        write(os.path.join(self.out, "cg.out.1"), dump("iiwa7/track/adv_1", 1000))
        write(os.path.join(self.out, "cg.out.2"), dump("iiwa7/track/adv_2", 2000, totals=False))
        r = run(CALLGRIND_REPORT, ["--parse-only", "--out", self.out])
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("cg.out.2", r.stderr)
        self.assertIn("no summary: or totals:", r.stderr)
        self.assertNotIn("Traceback", r.stderr)

    def corpus(self, rows, dumps):
        """OUT/calls.csv of the corpus rows (corpus_row) and one dump per (label, ir) in dumps."""
        write(os.path.join(self.out, "calls.csv"), CORPUS_HEADER + "".join(rows))
        for k, (label, ir) in enumerate(dumps):
            write(os.path.join(self.out, "cg.out.{}".format(k + 1)), dump(label, ir))

    def test_parse_only_passes_when_the_contract_held(self):
        self.corpus([corpus_row("iiwa7", "track", "adv_1"), corpus_row("iiwa7", "track", "adv_2")],
                    [("iiwa7/track/adv_1", 1000), ("iiwa7/track/adv_2", 2000)])
        r = run(CALLGRIND_REPORT, ["--parse-only", "--out", self.out])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("| iiwa7 | track | adversarial | 2 |", r.stdout)

    def test_parse_only_fails_for_a_broken_contract(self):
        # The run broke the contract (cfik_worst_case exited 1); --parse-only sees only the CSV.
        self.corpus([corpus_row("iiwa7", "track", "adv_1"),
                     corpus_row("iiwa7", "track", "nan_dt", contract="track iterations over budget")],
                    [("iiwa7/track/adv_1", 1000), ("iiwa7/track/nan_dt", 2000)])
        r = run(CALLGRIND_REPORT, ["--parse-only", "--out", self.out])
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("1 of the 2 calls in calls.csv broke the contract", r.stderr)
        self.assertIn("iiwa7/track/nan_dt: track iterations over budget", r.stderr)
        self.assertIn("| iiwa7 | track | adversarial | 2 |", r.stdout)  # the tables all the same
        self.assertNotIn("Traceback", r.stderr)

    def test_parse_only_fails_for_a_dump_without_a_row(self):
        self.corpus([corpus_row("iiwa7", "track", "adv_1")], [("iiwa7/track/adv_1", 1000), ("iiwa7/track/adv_2", 2000)])
        r = run(CALLGRIND_REPORT, ["--parse-only", "--out", self.out])
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("1 dumps have no row in calls.csv", r.stderr)
        self.assertIn("iiwa7/track/adv_2", r.stderr)

    def test_parse_only_fails_without_calls_csv(self):
        write(os.path.join(self.out, "cg.out.1"), dump("iiwa7/track/adv_1", 1000))
        r = run(CALLGRIND_REPORT, ["--parse-only", "--out", self.out])
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("contract of the 1 dumped calls is not known", r.stderr)

    def test_read_dump_raises_for_a_dump_without_totals(self):
        spec = importlib.util.spec_from_file_location("callgrind_report", CALLGRIND_REPORT)
        cg = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(cg)
        path = os.path.join(self.tmp.name, "cg.out.1")
        write(path, dump("a/b/c", 5, totals=False))
        with self.assertRaises(cg.DumpError):
            cg.read_dump(path)
        write(path, dump("a/b/c", 5))
        self.assertEqual(cg.read_dump(path), ("a/b/c", 5))


class ScenarioReport(Base):
    def scenario(self, name, calls):
        """OUT/<name>/ with calls.csv and one dump per (arm, cycle, ir) in calls."""
        d = os.path.join(self.out, name)
        rows = "".join("{0}/{1}/{2},{0},100,{1},{2},ok,3,1,1\n".format(name, arm, cycle) for arm, cycle, _ in calls)
        write(os.path.join(d, "calls.csv"), CALLS_HEADER + rows)
        for k, (arm, cycle, ir) in enumerate(calls):
            write(os.path.join(d, "cg.out.{}".format(k + 1)), dump("{}/{}/{}".format(name, arm, cycle), ir))

    def test_scenario_without_cfik_calls_does_not_stop_the_report(self):
        self.scenario("no_cfik", [])
        self.scenario("with_cfik", [("right", 0, 1000), ("right", 1, 3000)])
        r = run(SCENARIO_REPORT, ["--parse-only", "--out", self.out, "no_cfik", "with_cfik"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("No CFIK track calls counted: no_cfik.", r.stdout)
        self.assertIn("| with_cfik | right | 2 |", r.stdout)

    def partial(self, name, rows, dumped):
        """OUT/<name>/ with calls.csv of rows (arm, cycle, reproduced) and dumps of `dumped` only."""
        d = os.path.join(self.out, name)
        text = "".join("{0}/{1}/{2:05d},{0},100,{1},{2},converged,3,1,{3}\n".format(name, arm, cycle, rep)
                       for arm, cycle, rep in rows)
        write(os.path.join(d, "calls.csv"), CALLS_HEADER + text)
        for k, (arm, cycle) in enumerate(dumped):
            write(os.path.join(d, "cg.out.{}".format(k + 1)), dump("{}/{}/{:05d}".format(name, arm, cycle), 1000))

    def test_not_reproduced_call_without_a_dump_fails(self):
        # Two calls, the second not reproduced, and a dump of the first only: both are failures.
        self.partial("s", [("right", 0, 1), ("right", 1, 0)], [("right", 0)])
        r = run(SCENARIO_REPORT, ["--parse-only", "--out", self.out, "s"])
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("s: 1 of the 2 calls in calls.csv have no dump (first: s/right/00001)", r.stderr)
        self.assertIn("1 calls of s did not reproduce the loop's call (first: s/right/00001)", r.stderr)
        self.assertIn("| s | right | 1 |", r.stdout)  # what was measured is still reported
        self.assertNotIn("Traceback", r.stderr)

    def test_reproduced_call_without_a_dump_fails(self):
        self.partial("s", [("right", 0, 1), ("right", 1, 1)], [("right", 0)])
        r = run(SCENARIO_REPORT, ["--parse-only", "--out", self.out, "s"])
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("have no dump", r.stderr)
        self.assertNotIn("did not reproduce", r.stderr)

    def test_dump_without_a_row_fails(self):
        self.partial("s", [("right", 0, 1)], [("right", 0), ("right", 1)])
        r = run(SCENARIO_REPORT, ["--parse-only", "--out", self.out, "s"])
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("1 dumps have no row in calls.csv", r.stderr)

    def test_every_call_dumped_and_reproduced_passes(self):
        self.partial("s", [("right", 0, 1), ("right", 1, 1)], [("right", 0), ("right", 1)])
        r = run(SCENARIO_REPORT, ["--parse-only", "--out", self.out, "s"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("| s | right | 2 |", r.stdout)

    def test_unmeasured_scenario_fails_but_the_others_are_reported(self):
        os.makedirs(os.path.join(self.out, "never_run"))
        self.scenario("with_cfik", [("right", 0, 1000)])
        r = run(SCENARIO_REPORT, ["--parse-only", "--out", self.out, "never_run", "with_cfik"])
        self.assertEqual(r.returncode, 1)
        self.assertIn("never_run: not measured", r.stderr)
        self.assertIn("| with_cfik | right | 1 |", r.stdout)


class TrackBudget(Base):
    def fake_build(self, limit_violations):
        """A build folder whose bench/cfik_worst_case is run by a stand-in `valgrind` (two corpus
        track calls, dumps and calls.csv) and whose tools/cfik_sweep writes a summary.json with
        `limit_violations` and no collision, exiting 1 as cfik_sweep does for a violation.
        Returns (build folder, folder of the stand-in valgrind)."""
        build = os.path.join(self.tmp.name, "build")
        write(os.path.join(build, "bench", "cfik_worst_case"), "")
        rows = [corpus_row("iiwa7", "track", "normal_walk_0000", family="normal", group="normal"),
                corpus_row("iiwa7", "track", "adv_1")]
        bindir = os.path.join(self.tmp.name, "bin")
        write(os.path.join(bindir, "valgrind"), "#!{}\n".format(sys.executable) + textwrap.dedent("""\
            import sys
            out = [a.split("=", 1)[1] for a in sys.argv if a.startswith("--callgrind-out-file=")][0]
            with open(sys.argv[sys.argv.index("--csv") + 1], "w") as f:
                f.write({csv!r})
            for k, text in enumerate({dumps!r}):
                with open(out + "." + str(k + 1), "w") as f:
                    f.write(text)
            """).format(csv=CORPUS_HEADER + "".join(rows),
                        dumps=[dump("iiwa7/track/normal_walk_0000", 1000), dump("iiwa7/track/adv_1", 3000)]))
        summary = {"runs": 1, "collisions": 0, "runs_with_collision": 0, "limit_violations": limit_violations,
                   "holds": 0, "min_clearance_m": 0.05, "max_ee_error_m": {"p50": 0.001, "max": 0.002}}
        write(os.path.join(build, "tools", "cfik_sweep"), "#!{}\n".format(sys.executable) + textwrap.dedent("""\
            import json, os, sys
            out = sys.argv[sys.argv.index("--out") + 1]
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, "summary.json"), "w") as f:
                json.dump({summary!r}, f)
            sys.exit(1 if {summary!r}["limit_violations"] else 0)
            """).format(summary=summary))
        for path in (os.path.join(bindir, "valgrind"), os.path.join(build, "tools", "cfik_sweep")):
            os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
        return build, bindir

    def test_sweep_table_shows_limit_violations(self):
        build, bindir = self.fake_build(limit_violations=7)
        r = run(TRACK_BUDGET, ["--build", build, "--out", self.out, "--budgets", "1", "--runs", "1",
                               "--no-scenario-steps"], bindir)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("| runs with a collision | limit violations (all runs) |", r.stdout)
        for name in ("paper_a_human", "paper_b_dual_arm", "paper_c_three_arms"):
            self.assertIn("| 1 | {} | 0 / 1 | 7 | 0.0500 |".format(name), r.stdout)


if __name__ == "__main__":
    unittest.main()
