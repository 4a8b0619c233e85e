"""bench/worst_case/callgrind_report.py and scenario_report.py on synthetic callgrind dumps and a
stand-in `valgrind` (no valgrind, no cfik binary needed). Standard library only."""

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
CALLS_HEADER = "label,scenario,rate_hz,arm,cycle,status,iterations,pairs_in_region,reproduced\n"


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

    def test_unmeasured_scenario_fails_but_the_others_are_reported(self):
        os.makedirs(os.path.join(self.out, "never_run"))
        self.scenario("with_cfik", [("right", 0, 1000)])
        r = run(SCENARIO_REPORT, ["--parse-only", "--out", self.out, "never_run", "with_cfik"])
        self.assertEqual(r.returncode, 1)
        self.assertIn("never_run: not measured", r.stderr)
        self.assertIn("| with_cfik | right | 1 |", r.stdout)


if __name__ == "__main__":
    unittest.main()
