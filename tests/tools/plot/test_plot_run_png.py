"""tools/plot/plot_run.py end to end: the PNGs of synthetic report folders (needs matplotlib).

Run as a script (ctest), it exits 77 (skipped) when this interpreter has no matplotlib."""

import importlib.util
import os
import subprocess
import sys
import tempfile
import unittest

from report_fixture import PLOT_RUN, make_report

HAVE_MATPLOTLIB = importlib.util.find_spec("matplotlib") is not None
PNGS = ("joints_left.png", "clearance.png", "ee_error.png", "top_view.png")

# Runs plot_run.py as __main__ with Axes.set_title also printing "TITLE: <text>" on stderr.
WITH_TITLES = """
import runpy, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.axes
set_title = matplotlib.axes.Axes.set_title
def traced(self, label, *args, **kwargs):
    print("TITLE: " + label, file=sys.stderr)
    return set_title(self, label, *args, **kwargs)
matplotlib.axes.Axes.set_title = traced
sys.argv = sys.argv[1:]
runpy.run_path(sys.argv[0], run_name="__main__")
"""


@unittest.skipUnless(HAVE_MATPLOTLIB, "matplotlib is not installed for " + sys.executable)
class Pngs(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)

    def plot(self, folder):
        """Runs plot_run.py on folder, checks the four PNGs; returns the titles it set."""
        r = subprocess.run([sys.executable, "-c", WITH_TITLES, PLOT_RUN, folder], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, universal_newlines=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        for name in PNGS:
            with open(os.path.join(folder, name), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", name)
        return [line[len("TITLE: "):] for line in r.stderr.splitlines() if line.startswith("TITLE: ")]

    def test_cfik_off_report_titles(self):
        titles = self.plot(make_report(self.folder("off_titles"), avoidance=False, nulls=False))
        self.assertIn("left: joint paths (CFIK off)", titles)
        self.assertIn("minimum clearance per pair (CFIK off)", titles)
        self.assertFalse([t for t in titles if "CFIK on" in t], titles)

    def folder(self, name):
        return os.path.join(self.tmp.name, name)

    def test_cfik_off_report_with_a_stale_comparison_folder(self):
        # The stale no_avoidance/ cannot be plotted (other columns): this passes only if it is unused.
        self.plot(make_report(self.folder("off"), avoidance=False, stale_off=True, nulls=False))

    def test_nulls_in_humans_and_static(self):
        self.plot(make_report(self.folder("nulls"), nulls=True))

    def test_duplicate_pair_names_with_comparison_and_many_pairs(self):
        # Two pairs share a name; 21 pairs need more than the 18 colours.
        pairs = ["left-box", "left-box"] + ["left-o{}".format(i) for i in range(19)]
        self.plot(make_report(self.folder("dup"), with_off=True, pairs=pairs, nulls=False))

if __name__ == "__main__":
    if not HAVE_MATPLOTLIB:
        print("SKIPPED: matplotlib is not installed for " + sys.executable)
        sys.exit(77)
    unittest.main()
