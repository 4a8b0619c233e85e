"""firmware/baremetal/compare_output.py on small synthetic outputs of the step program.
Standard library only. COMPARE_OUTPUT in the environment points it at another copy of the script
(to show that a test fails on an older one)."""

import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.environ.get(
    "COMPARE_OUTPUT",
    os.path.join(HERE, "..", "..", "..", "firmware", "baremetal", "compare_output.py"))

# A few lines as the step program prints them (console.cpp: reals with 12 decimals).
REFERENCE = """\
X_BE 0.123456789012 -0.500000000000 1.000000000000
clearance 0 0.250000000000
cycle 1 converged 3 0.010000000000 -0.020000000000
# stack used (bytes): 18900
final 0.000000000001 0.000000000000
"""


class CompareOutput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)

    def write(self, name, text):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def compare(self, reference, candidate, *args):
        ref = self.write("ref.txt", reference)
        got = self.write("got.txt", candidate)
        return subprocess.run([sys.executable, SCRIPT, ref, got] + list(args),
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              universal_newlines=True, timeout=60)

    def assertAgree(self, reference, candidate, *args):
        r = self.compare(reference, candidate, *args)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("agree", r.stdout)
        return r

    def assertDiffer(self, reference, candidate, *args):
        r = self.compare(reference, candidate, *args)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        return r

    def test_identical_outputs_pass(self):
        r = self.assertAgree(REFERENCE, REFERENCE)
        self.assertIn("4 lines, 11 numbers, max |diff| 0", r.stdout)

    def test_empty_outputs_fail(self):
        self.assertDiffer("", "")

    def test_only_comment_lines_fail(self):
        self.assertDiffer("# stack used (bytes): 1\n", "# stack used (bytes): 2\n")

    def test_empty_candidate_fails(self):
        self.assertDiffer(REFERENCE, "")

    def test_words_only_fail(self):
        # Nothing numeric compared: no evidence that the runs computed the same.
        self.assertDiffer("status converged\n", "status converged\n")

    def test_nan_on_both_sides_fails(self):
        text = REFERENCE.replace("0.250000000000", "nan")
        r = self.assertDiffer(text, text)
        self.assertIn("not finite", r.stderr)

    def test_inf_and_big_on_both_sides_fail(self):
        for token in ("inf", "-inf", "+big", "-big", "NaN", "Infinity"):
            with self.subTest(token=token):
                text = REFERENCE.replace("-0.500000000000", token)
                self.assertDiffer(text, text)

    def test_nan_on_one_side_fails(self):
        self.assertDiffer(REFERENCE, REFERENCE.replace("0.250000000000", "nan"))

    def test_difference_of_1e_10_fails(self):
        self.assertDiffer(REFERENCE, REFERENCE.replace("0.123456789012", "0.123456789112"))

    def test_difference_in_the_last_printed_digit_passes(self):
        self.assertAgree(REFERENCE, REFERENCE.replace("0.123456789012", "0.123456789013"))

    def test_fewer_lines_fail(self):
        fewer = "".join(REFERENCE.splitlines(keepends=True)[:-1])
        self.assertDiffer(REFERENCE, fewer)

    def test_more_lines_fail(self):
        self.assertDiffer(REFERENCE, REFERENCE + "extra 1.000000000000\n")

    def test_different_word_fails(self):
        self.assertDiffer(REFERENCE, REFERENCE.replace("converged", "stalled"))

    def test_comment_lines_are_ignored(self):
        candidate = REFERENCE.replace("# stack used (bytes): 18900",
                                      "# stack used (bytes): 4\n# stack reserved (bytes): 32768")
        candidate = "# target only\n" + candidate
        self.assertAgree(REFERENCE, candidate)

    def test_tolerance_option(self):
        moved = REFERENCE.replace("0.123456789012", "0.123456789112")
        self.assertAgree(REFERENCE, moved, "--tol", "1e-9")
        self.assertAgree(REFERENCE, moved, "--key-tol", "X_BE=1e-9")

    def test_tolerance_that_is_not_finite_and_non_negative_is_a_usage_error(self):
        # A nan tolerance would pass any difference (d > nan is false).
        moved = REFERENCE.replace("0.123456789012", "1.123456789012")
        for bad in ("nan", "inf", "-1e-9", "x"):
            for args in (("--tol", bad), ("--key-tol", "X_BE=" + bad)):
                r = self.compare(REFERENCE, moved, *args)
                self.assertEqual(r.returncode, 2, f"{args}: {r.stdout}{r.stderr}")

    def test_missing_file_is_a_usage_error(self):
        ref = self.write("ref.txt", REFERENCE)
        r = subprocess.run([sys.executable, SCRIPT, ref, os.path.join(self.tmp.name, "none.txt")],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=60)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)


if __name__ == "__main__":
    unittest.main()
