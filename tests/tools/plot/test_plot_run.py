"""tools/plot/plot_run.py without matplotlib: what it reads, which files it uses, the titles, and
the clear errors for folders it cannot plot. Standard library only."""

import importlib.util
import math
import os
import subprocess
import sys
import tempfile
import unittest

from report_fixture import PLOT_RUN, make_report, make_sweep, write


def load_plot_run():
    spec = importlib.util.spec_from_file_location("plot_run", PLOT_RUN)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run_plot_run(folder):
    return subprocess.run([sys.executable, PLOT_RUN, folder], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=60)


class Base(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.pr = load_plot_run()

    def folder(self, name="report"):
        return os.path.join(self.tmp.name, name)


class TitlesAndFiles(Base):
    def test_cfik_off_report_is_titled_cfik_off_and_ignores_a_stale_folder(self):
        d = make_report(self.folder(), avoidance=False, stale_off=True)
        p = self.pr.plan(d)
        self.assertEqual(p["on_label"], "CFIK off")
        self.assertIsNone(p["off_folder"], "a no_avoidance/ that summary.json does not list is stale")
        title = self.pr.joints_title("left", p["on_label"], p["off_folder"] is not None)
        self.assertIn("CFIK off", title)
        self.assertNotIn("CFIK on", title)
        self.assertNotIn("CFIK on", self.pr.clearance_title(p["on_label"], False))

    def test_cfik_on_report_with_stale_folder_draws_no_comparison(self):
        d = make_report(self.folder(), avoidance=True, stale_off=True)
        p = self.pr.plan(d)
        self.assertEqual(p["on_label"], "CFIK on")
        self.assertIsNone(p["off_folder"])
        self.assertIsNone(self.pr.off_table(p["off_folder"], "left.csv"))
        self.assertNotIn("dashed", self.pr.joints_title("left", p["on_label"], False))

    def test_cfik_on_report_with_comparison(self):
        d = make_report(self.folder(), avoidance=True, with_off=True)
        p = self.pr.plan(d)
        self.assertEqual(p["off_folder"], os.path.join(d, "no_avoidance"))
        self.assertIsNotNone(self.pr.off_table(p["off_folder"], "left.csv"))
        self.assertEqual(self.pr.joints_title("left", "CFIK on", True),
                         "left: joint paths (solid: CFIK on, dashed: CFIK off)")

    def test_arms_come_from_summary_not_from_every_csv(self):
        d = make_report(self.folder(), arms=("left", "right"),
                        extra_files={"runs.csv": "run,seed\n0,1\n", "commanded_vs_actual.csv": "cycle\n0\n"})
        p = self.pr.plan(d)
        self.assertEqual([a for a, _ in p["arms"]], ["left", "right"])

    def test_listed_arm_without_csv_is_an_error(self):
        d = make_report(self.folder())
        os.remove(os.path.join(d, "left.csv"))
        with self.assertRaisesRegex(self.pr.ReportError, "left"):
            self.pr.plan(d)


class FoldersItCannotPlot(Base):
    def check_clear_error(self, folder, pattern):
        r = run_plot_run(folder)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        self.assertRegex(r.stderr, pattern)

    def test_sweep_folder(self):
        self.check_clear_error(make_sweep(self.folder()), r"plot_run: .*cfik_sweep summary.*not a cfik_run report")

    def test_missing_summary(self):
        d = make_report(self.folder(), nulls=False)
        os.remove(os.path.join(d, "summary.json"))
        self.check_clear_error(d, r"plot_run: .*no summary\.json")

    def test_unreadable_summary(self):
        d = make_report(self.folder(), nulls=False)
        write(os.path.join(d, "summary.json"), '{"arms": ["left"], "avoidance": tru')
        self.check_clear_error(d, r"plot_run: cannot read .*summary\.json")

    def test_summary_without_avoidance(self):
        d = make_report(self.folder(), nulls=False)
        write(os.path.join(d, "summary.json"), '{"arms": ["left"]}')
        self.check_clear_error(d, r"plot_run: .*\"avoidance\"")


class NullsAndDuplicates(Base):
    def test_nulls_in_humans_csv(self):
        humans = self.pr.read_humans(make_report(self.folder()))
        t, x, y, th = humans["person"]
        self.assertEqual(t, [0.0, 0.01, 0.02, 0.03])
        self.assertTrue(math.isnan(x[0]) and math.isnan(y[0]) and math.isnan(th[0]) and math.isnan(y[3]))
        self.assertEqual(x[1:], [2.0, 1.9, 1.8])
        self.assertEqual(self.pr.first_finite(x, y), (2.0, 0.1))

    def test_nulls_in_static_csv(self):
        shapes = self.pr.read_statics(make_report(self.folder()))
        self.assertEqual(len(shapes[("table", "box")]), 4)  # the row with a null is left out
        self.assertEqual(shapes[("post", "cylinder")], [(1.0, 0.5, 0.1)])
        self.assertEqual(shapes[("torso", "sphere")], [(0.0, 0.0, 0.2)])

    def test_duplicate_clearance_columns_are_read_by_position(self):
        d = make_report(self.folder(), pairs=("left-box", "left-box", "left-person"))
        table = self.pr.Table(os.path.join(d, "clearance.csv"))
        self.assertEqual(table.header, ["t_s", "left-box", "left-box", "left-person"])
        self.assertEqual(len(table.columns), 4)
        first, second = table.floats(1), table.floats(2)
        self.assertEqual(len(first), 5)
        self.assertNotEqual(first[0], second[0])  # two different columns, not one merged


class PairColours(unittest.TestCase):
    def setUp(self):
        self.pr = load_plot_run()

    def test_no_pair_in_red_and_no_repeats(self):
        reds = {"#ff0000", "#d62728", "#ff9896", "red", "r", "tab:red", self.pr.CONTACT_COLOR.lower()}
        styles = self.pr.pair_styles(40)
        self.assertEqual(len(set(styles)), 40)
        for color, _ in styles:
            self.assertNotIn(color.lower(), reds)
        self.assertEqual(len({c for c, _ in styles[:18]}), 18)  # 18 colours before any marker


if __name__ == "__main__":
    unittest.main()
