"""model_gen error cases (ctest: model_gen_errors_py).

Every malformed model file must stop `python3 -m model_gen generate` with exit status 2 and one
message `model_gen: error: FILE:LINE: FIELD: what is wrong` (docs/model-format.md, "Errors"),
without writing a header. import-urdf errors name the file and the offending link or joint (URDF
elements carry no line numbers in xml.etree, so those messages have none).

Standard library only; runs with any python3 that has the generator's dependencies:
    cd tests/model_gen && python3 -m unittest -v test_model_gen_errors
"""

import contextlib
import io
import os
import re
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest
from types import SimpleNamespace

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if REPO not in sys.path:
    sys.path.insert(0, REPO)

from model_gen import __main__ as cli  # noqa: E402  (the command line's main(argv))

# A small valid arm. Each test changes one line (or drops one) and names the line the error must
# point at.
VALID = textwrap.dedent(
    """\
    name: tiny
    kind: arm
    convention: standard
    joints:
      - name: j1
        a: 0.1
        alpha: "pi/2"
        d: 0.2
        min: -1
        max: 1
        vmax: 1.5
      - name: j2
        a: 0.3
        alpha: 0
        d: 0
        min: -2
        max: 2
        vmax: 1.5
    tools:
      flange: {xyz: [0, 0, 0.05]}
    tool: flange
    points:
      elbow: {link: 1, at: [0, 0, 0]}
    sphere_sets:
      main:
        spheres:
          - {name: s1, link: 1, centre: [0, 0, 0], radius: 0.1}
          - {name: s2, link: 2, centre: [0.1, 0, 0], radius: 0.1}
      both:
        include: [main]
    """
)

VALID_CHAIN = textwrap.dedent(
    """\
    name: tiny_chain
    kind: arm
    convention: chain
    joints:
      - name: j1
        origin: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}
        axis: [0, 0, 1]
        min: -1
        max: 1
        vmax: 1
    sphere_sets:
      main:
        spheres:
          - {name: s1, link: 1, centre: [0, 0, 0], radius: 0.1}
    """
)

URDF = textwrap.dedent(
    """\
    <?xml version="1.0"?>
    <robot name="two_link">
      <link name="base"/>
      <link name="l1"/>
      <link name="l2"/>
      <link name="l3"/>
      <joint name="j1" type="revolute">
        <parent link="base"/><child link="l1"/>
        <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" velocity="1"/>
      </joint>
      <joint name="j2" type="revolute">
        <parent link="l1"/><child link="l2"/>
        <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/>
        <limit lower="-1" upper="1" velocity="1"/>
      </joint>
      <joint name="slide" type="prismatic">
        <parent link="l2"/><child link="l3"/>
        <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
        <limit lower="0" upper="0.1" velocity="1"/>
      </joint>
    </robot>
    """
)


def line_of(text, fragment):
    """1-based line of the first line of `text` that contains `fragment`."""
    for i, line in enumerate(text.splitlines(), start=1):
        if fragment in line:
            return i
    raise AssertionError(f"fragment {fragment!r} not in the model text")


def replace_once(text, old, new):
    assert text.count(old) == 1, f"{old!r} must occur exactly once"
    return text.replace(old, new)


class _GeneratorCase(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="model_gen_errors_")
        self.tmp = self._tmp.name
        self.out = os.path.join(self.tmp, "out")

    def tearDown(self):
        self._tmp.cleanup()

    def run_model_gen(self, *args):
        """`python3 -m model_gen ARGS`, in this process (fast): returncode, stdout, stderr.

        An exception other than the generator's ModelError propagates and fails the test, as a
        traceback would. CommandLine below runs a few cases as real processes.
        """
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                rc = cli.main(list(args))
            except SystemExit as exc:  # argparse usage errors
                rc = exc.code
        return SimpleNamespace(returncode=rc, stdout=out.getvalue(), stderr=err.getvalue())

    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def generate(self, text, name="tiny.yaml"):
        path = self.write(name, text)
        return path, self.run_model_gen("generate", path, "-o", self.out)

    def assert_model_error(self, text, field, line, *words):
        """Exit 2, one message 'model_gen: error: FILE:LINE: FIELD: ...' and no header written."""
        path, proc = self.generate(text)
        self.assertEqual(proc.returncode, 2, f"stdout: {proc.stdout}\nstderr: {proc.stderr}")
        msg = proc.stderr.strip()
        pattern = rf"^model_gen: error: {re.escape(path)}:{line}: {re.escape(field)}: \S.*$"
        self.assertRegex(msg, pattern, "the message must name the file, the line and the field")
        self.assertNotIn("Traceback", proc.stderr)
        for w in words:
            self.assertIn(w, msg)
        written = os.listdir(self.out) if os.path.isdir(self.out) else []
        self.assertEqual(written, [], "no header may be written for a malformed model")
        return msg


class GenerateErrors(_GeneratorCase):
    def test_valid_models_generate(self):
        # The baselines are valid, so each error below comes from its one change.
        for text, name in ((VALID, "tiny"), (VALID_CHAIN, "tiny_chain")):
            path, proc = self.generate(text, f"{name}.yaml")
            self.assertEqual(proc.returncode, 0, proc.stderr)
            self.assertTrue(os.path.isfile(os.path.join(self.out, f"{name}.hpp")))

    def test_missing_field(self):
        text = replace_once(VALID, "    d: 0.2\n", "")
        # A missing key is reported at the mapping that lacks it (the joint's first line).
        self.assert_model_error(text, "joints[0].d", line_of(text, "- name: j1"), "missing")

    def test_missing_top_level_field(self):
        text = VALID.split("sphere_sets:")[0]
        self.assert_model_error(text, "sphere_sets", 1, "missing")

    def test_wrong_list_length(self):
        text = replace_once(VALID, "centre: [0.1, 0, 0]", "centre: [0.1, 0]")
        self.assert_model_error(text, "sphere_sets.main.spheres[1].centre", line_of(text, "name: s2"),
                                "expected 3 entries, got 2")

    def test_wrong_list_length_of_a_pose(self):
        text = replace_once(VALID, "flange: {xyz: [0, 0, 0.05]}", "flange: {xyz: [0, 0, 0.05, 1]}")
        self.assert_model_error(text, "tools.flange.xyz", line_of(text, "flange: {"), "expected 3 entries")

    def test_non_number(self):
        text = replace_once(VALID, "    d: 0.2", "    d: abc")
        self.assert_model_error(text, "joints[0].d", line_of(text, "d: abc"), "expected a number", "abc")

    def test_non_number_angle(self):
        text = replace_once(VALID, 'alpha: "pi/2"', 'alpha: "half a turn"')
        self.assert_model_error(text, "joints[0].alpha", line_of(text, "half a turn"), "angle")

    def test_unknown_convention(self):
        text = replace_once(VALID, "convention: standard", "convention: denavit")
        self.assert_model_error(text, "convention", line_of(text, "convention:"), "unknown convention", "denavit")

    def test_unknown_kind(self):
        text = replace_once(VALID, "kind: arm", "kind: robot")
        self.assert_model_error(text, "kind", 2, "unknown kind")

    def test_sphere_on_a_link_that_does_not_exist(self):
        text = replace_once(VALID, "{name: s2, link: 2,", "{name: s2, link: 3,")
        self.assert_model_error(text, "sphere_sets.main.spheres[1].link", line_of(text, "name: s2"),
                                "link 3 does not exist")

    def test_negative_link(self):
        text = replace_once(VALID, "{name: s1, link: 1,", "{name: s1, link: -1,")
        self.assert_model_error(text, "sphere_sets.main.spheres[0].link", line_of(text, "name: s1"), "does not exist")

    def test_point_on_a_link_that_does_not_exist(self):
        text = replace_once(VALID, "elbow: {link: 1,", "elbow: {link: 9,")
        self.assert_model_error(text, "points.elbow.link", line_of(text, "elbow:"), "link 9 does not exist")

    def test_min_greater_than_max(self):
        text = replace_once(VALID, "    min: -2\n", "    min: 3\n")
        self.assert_model_error(text, "joints[1].min", line_of(text, "min: 3"), "min", "max")

    def test_min_equal_to_max(self):
        # docs/model-format.md: `min < max` is required.
        text = replace_once(VALID, "    min: -2\n", "    min: 2\n")
        self.assert_model_error(text, "joints[1].min", line_of(text, "min: 2"), "min", "max")

    def test_non_positive_radius(self):
        for radius in ("0", "-0.1"):
            with self.subTest(radius=radius):
                text = replace_once(VALID, "centre: [0, 0, 0], radius: 0.1}", f"centre: [0, 0, 0], radius: {radius}}}")
                self.assert_model_error(text, "sphere_sets.main.spheres[0].radius", line_of(text, "name: s1"),
                                        "radius must be > 0")

    def test_non_positive_velocity_limit(self):
        text = replace_once(VALID, "    vmax: 1.5\n  - name: j2", "    vmax: 0\n  - name: j2")
        self.assert_model_error(text, "joints[0].vmax", line_of(text, "vmax: 0"), "> 0")

    def test_zero_axis(self):
        text = replace_once(VALID_CHAIN, "axis: [0, 0, 1]", "axis: [0, 0, 0]")
        self.assert_model_error(text, "joints[0].axis", line_of(text, "axis:"), "zero")

    def test_non_unit_axis(self):
        text = replace_once(VALID_CHAIN, "axis: [0, 0, 1]", "axis: [0, 0, 2]")
        self.assert_model_error(text, "joints[0].axis", line_of(text, "axis:"), "unit")

    def test_unknown_include(self):
        text = replace_once(VALID, "include: [main]", "include: [main, gripper]")
        self.assert_model_error(text, "sphere_sets.both.include[1]", line_of(text, "include:"),
                                "unknown sphere set", "gripper")

    def test_unknown_tool(self):
        text = replace_once(VALID, "tool: flange", "tool: gripper")
        self.assert_model_error(text, "tool", line_of(text, "tool: gripper"), "gripper")

    def test_bad_yaml(self):
        text = replace_once(VALID, "    a: 0.3\n", "    a: 0.3: 4\n")
        self.assert_model_error(text, "yaml", line_of(text, "a: 0.3: 4"), "mapping values")

    def test_bad_yaml_unclosed_bracket(self):
        text = replace_once(VALID, "centre: [0.1, 0, 0]", "centre: [0.1, 0, 0")
        path, proc = self.generate(text)
        self.assertEqual(proc.returncode, 2)
        # PyYAML notices the missing ']' where the flow sequence cannot continue: at or after the
        # line with the error.
        m = re.match(rf"^model_gen: error: {re.escape(path)}:(\d+): yaml: ", proc.stderr)
        self.assertIsNotNone(m, proc.stderr)
        self.assertGreaterEqual(int(m.group(1)), line_of(text, "name: s2"))

    def test_empty_file(self):
        self.assert_model_error("", "file", 1, "empty")

    def test_missing_file(self):
        path = os.path.join(self.tmp, "nope.yaml")
        proc = self.run_model_gen("generate", path, "-o", self.out)
        self.assertEqual(proc.returncode, 2)
        self.assertIn(path, proc.stderr)
        self.assertNotIn("Traceback", proc.stderr)


class InputHardening(_GeneratorCase):
    """What a YAML file can say that is not a model: each is an error with a location."""

    def test_unknown_field(self):
        text = replace_once(VALID, "    d: 0.2\n", "    d: 0.2\n    offest: 0.5\n")
        self.assert_model_error(text, "joints[0].offest", line_of(text, "offest"), "unknown field")

    def test_duplicate_key(self):
        text = replace_once(VALID, "    d: 0.2\n", "    d: 0.2\n    d: 5\n")
        self.assert_model_error(text, "joints[0].d", line_of(text, "d: 5"), "given twice")

    def test_duplicate_sphere_set(self):
        text = VALID + "  main:\n    spheres:\n      - {name: s9, link: 1, centre: [0, 0, 0], radius: 0.1}\n"
        last_main = len(text.splitlines()) - 2
        self.assert_model_error(text, "sphere_sets.main", last_main, "given twice")

    def test_merge_key(self):
        text = replace_once(VALID, "  flange: {xyz: [0, 0, 0.05]}\n",
                            "  flange: &f {xyz: [0, 0, 0.05]}\n  other: {<<: *f, rpy: [0, 0, 1]}\n")
        self.assert_model_error(text, "tools.other.<<", line_of(text, "other:"), "merge keys")

    def test_complex_key(self):
        text = replace_once(VALID, "  elbow: {link: 1, at: [0, 0, 0]}\n", "  elbow: {link: 1, at: [0, 0, 0]}\n  ? [a, b]\n  : 1\n")
        self.assert_model_error(text, "points", line_of(text, "? [a, b]"), "plain text")

    def test_tags(self):
        for value in ("!foo 0.2", "!!int abc", "!!python/object:os.system x"):
            with self.subTest(value=value):
                text = replace_once(VALID, "    d: 0.2\n", f"    d: {value}\n")
                self.assert_model_error(text, "joints[0].d", line_of(text, "    d: !"), "cannot read the value")

    def test_recursive_alias_and_deep_nesting(self):
        text = replace_once(VALID, "  elbow: {link: 1, at: [0, 0, 0]}\n", "  elbow: &e {link: 1, at: [0, 0, 0], self: *e}\n")
        _, proc = self.generate(text)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn("nested deeper than", proc.stderr)
        self.assertNotIn("Traceback", proc.stderr)
        deep = VALID + "x: " + "[" * 3000 + "]" * 3000 + "\n"
        _, proc = self.generate(deep)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn("nested too deeply", proc.stderr)
        self.assertNotIn("Traceback", proc.stderr)

    def test_huge_numbers(self):
        for value in ("1" + "0" * 400, "1.0e+308", "1.0e+7"):
            with self.subTest(value=value):
                text = replace_once(VALID, "    d: 0.2\n", f"    d: {value}\n")
                self.assert_model_error(text, "joints[0].d", line_of(text, f"d: {value}"), "out of range")
        text = replace_once(VALID, "    min: -1\n", "    min: -400000*pi\n")
        self.assert_model_error(text, "joints[0].min", line_of(text, "min: -400000"), "out of range")

    def test_yaml_1_2_exponents_are_numbers(self):
        # PyYAML alone would read 2e-1 as text; the generator takes it as 0.2, as YAML 1.2 does.
        path, proc = self.generate(replace_once(VALID, "    d: 0.2\n", "    d: 2e-1\n"))
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(os.path.join(self.out, "tiny.hpp"), encoding="utf-8") as f:
            header = f.read()
        self.assertRegex(header, r"kDhD = \{\s*0\.2[0,]")
        # Quoted, it stays text.
        shutil.rmtree(self.out)
        self.assert_model_error(replace_once(VALID, "    d: 0.2\n", '    d: "2e-1"\n'), "joints[0].d", 8, "expected a number")

    def test_names_that_are_not_cpp_names(self):
        self.assert_model_error(replace_once(VALID, "name: tiny", "name: int"), "name", 1, "keyword")
        self.assert_model_error(replace_once(VALID, "name: tiny", "name: points"), "name", 1, "reserved")
        self.assert_model_error(replace_once(VALID, "name: tiny", "name: spheres_x"), "name", 1, "reserved")
        text = replace_once(VALID, "  flange: {xyz: [0, 0, 0.05]}\n", "  flange: {xyz: [0, 0, 0.05]}\n  class: {xyz: [0, 0, 0]}\n")
        self.assert_model_error(text, "tools.class", line_of(text, "class:"), "keyword")

    def test_text_that_would_break_the_header(self):
        text = VALID + "sources: {R: 'see C:\\'}\n"
        self.assert_model_error(text, "sources.R", line_of(text, "sources:"), "backslash")
        body = textwrap.dedent(
            """\
            name: blob
            kind: body
            frame: "H\\n#error injected"
            sphere_sets:
              all:
                spheres:
                  - {centre: [0, 0, 0], radius: 0.1}
            """
        )
        self.assert_model_error(body, "frame", 3, "line breaks")

    def test_line_breaks_at_either_end_of_a_name_or_text(self):
        # "$" matched before a final newline and the text check stripped first: all of these
        # used to pass and wrote a raw line break into a // comment or a string literal.
        cases = [
            ('name: tiny\n', 'name: "tiny\\n"\n', "name"),
            ("  - name: j1\n", '  - name: "j1\\n"\n', "joints[0].name"),
            ("  elbow: {link", '  "elbow\\n": {link', "points.elbow\\n"),
        ]
        for old, new, field in cases:
            with self.subTest(field=field):
                text = replace_once(VALID, old, new)
                line = line_of(text, new.strip()[:8])
                self.assert_model_error(text, field, line)
        for frame in ('"\\n#error injected"', '"H\\n"', '"\\nH"'):
            with self.subTest(frame=frame):
                body = f"name: blob\nkind: body\nframe: {frame}\nsphere_sets:\n  all:\n    spheres:\n      - {{centre: [0, 0, 0], radius: 0.1}}\n"
                self.assert_model_error(body, "frame", 3, "line breaks")

    def test_model_names_that_would_meet_the_headers_own_names(self):
        # S is the header's template parameter, Frames / JointVector its types, __LINE__ and
        # linux macros; every name inside the header is prefixed (k_, spheres_) but this one.
        for name in ("S", "Frames", "JointVector", "Tiny", "__LINE__", "linux", "errno", "_tiny", "ti__ny"):
            with self.subTest(name=name):
                text = replace_once(VALID, "name: tiny\n", f"name: {name}\n")
                self.assert_model_error(text, "name", 1)

    def test_reserved_identifiers_elsewhere(self):
        for old, new, field in (("  elbow: {link", "  _Elbow: {link", "points._Elbow"),
                                ("  elbow: {link", "  el__bow: {link", "points.el__bow"),
                                ("  - name: j1\n", "  - name: __j1\n", "joints[0].name")):
            with self.subTest(new=new):
                text = replace_once(VALID, old, new)
                self.assert_model_error(text, field, line_of(text, new.strip()[:6]))

    def test_yaml_1_1_number_forms(self):
        # PyYAML read these as 8.0, 90.0, 31, 1000 and 0.0; a model file means none of them.
        for value in ("010", "1:30", "0x1F", "0b101", "1_000", "1e-400", "1.5e-400"):
            with self.subTest(value=value):
                text = replace_once(VALID, "    d: 0.2\n", f"    d: {value}\n")
                self.assert_model_error(text, "joints[0].d", line_of(text, f"d: {value}"))

    def test_plain_decimals_still_read(self):
        for value, expected in (("0.2", 0.2), ("2e-1", 0.2), ("+0.2", 0.2), (".2", 0.2), ("0", 0.0), ("-0.0", 0.0)):
            with self.subTest(value=value):
                text = replace_once(VALID, "    d: 0.2\n", f"    d: {value}\n")
                path, proc = self.generate(text)
                self.assertEqual(proc.returncode, 0, proc.stderr)

    def test_tags_on_lists_and_mappings(self):
        text = replace_once(VALID, "tools:\n", "tools: !foo\n")
        self.assert_model_error(text, "tools", line_of(text, "tools: !foo"), "tags")
        text = replace_once(VALID, "joints:\n", "joints: !!python/object/apply:os.system\n")
        self.assert_model_error(text, "joints", line_of(text, "joints: !!"), "tags")

    def test_alias_expansion_is_bounded(self):
        # 829 bytes that expand to 10^7 values took 94 s and 2 GB before the limit.
        levels = ["a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]"]
        for k in range(1, 7):
            levels.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]")
        text = VALID + "x_bomb:\n" + "\n".join("  " + l for l in levels) + "\n"
        path, proc = self.generate(text)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertRegex(proc.stderr.strip(), rf"^model_gen: error: {re.escape(path)}:\d+: x_bomb\.a\d.*: more than 100000 values")
        self.assertFalse(os.path.isdir(self.out) and os.listdir(self.out))

    def test_not_utf8(self):
        path = os.path.join(self.tmp, "latin1.yaml")
        with open(path, "wb") as f:
            f.write(VALID.encode("utf-8") + b"# caf\xe9\n")
        proc = self.run_model_gen("generate", path, "-o", self.out)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertRegex(proc.stderr.strip(), rf"^model_gen: error: {re.escape(path)}: file: not UTF-8")

    def test_output_that_is_a_file(self):
        path = self.write("tiny.yaml", VALID)
        blocker = self.write("blocker", "")
        proc = self.run_model_gen("generate", path, "-o", blocker)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn("cannot write", proc.stderr)

    def test_two_models_with_one_name_write_nothing(self):
        a = self.write("a.yaml", VALID)
        b = self.write("b.yaml", VALID)
        proc = self.run_model_gen("generate", a, b, "-o", self.out)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn("also the name of", proc.stderr)
        self.assertFalse(os.path.isdir(self.out) and os.listdir(self.out))

    def test_a_bad_second_file_writes_no_header(self):
        a = self.write("a.yaml", VALID)
        b = self.write("b.yaml", replace_once(VALID_CHAIN, "    vmax: 1\n", "    vmax: -1\n"))
        proc = self.run_model_gen("generate", a, b, "-o", self.out)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertFalse(os.path.isdir(self.out) and os.listdir(self.out))

    def test_expect_name(self):
        # The build passes the file's stem: a copied iiwa7.yaml that keeps "name: iiwa7" must not
        # replace iiwa7.hpp.
        path = self.write("my_arm.yaml", VALID)
        proc = self.run_model_gen("generate", path, "--expect-name", "my_arm", "-o", self.out)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn("expects 'my_arm'", proc.stderr)
        self.assertFalse(os.path.isdir(self.out) and os.listdir(self.out))
        proc = self.run_model_gen("generate", path, "--expect-name", "tiny", "-o", self.out)
        self.assertEqual(proc.returncode, 0, proc.stderr)

    def test_chain_axis_is_made_unit(self):
        # Six decimals are within the 1e-6 tolerance; the header then holds the unit vector.
        text = replace_once(VALID_CHAIN, "axis: [0, 0, 1]", "axis: [0, 0.707107, 0.707107]")
        path, proc = self.generate(text, "tiny_chain.yaml")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        from model_gen import model

        axis = model.load(path).joints[0].axis
        self.assertAlmostEqual(sum(x * x for x in axis), 1.0, places=15)
        self.assertEqual(axis[1], axis[2])

    def test_points_on_a_body(self):
        body = textwrap.dedent(
            """\
            name: blob
            kind: body
            points:
              nose: {link: 7, at: [0, 0, 0]}
            sphere_sets:
              all:
                spheres:
                  - {centre: [0, 0, 0], radius: 0.1}
            """
        )
        self.assert_model_error(body, "points", line_of(body, "nose:"), "arms only")


class ImportUrdfErrors(_GeneratorCase):
    def import_urdf(self, root, tip):
        urdf = self.write("two_link.urdf", URDF)
        out = os.path.join(self.tmp, "imported.yaml")
        return urdf, out, self.run_model_gen("import-urdf", urdf, "--root", root, "--tip", tip, "-o", out)

    def assert_urdf_error(self, root, tip, field, *words):
        urdf, out, proc = self.import_urdf(root, tip)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertRegex(proc.stderr.strip(), rf"^model_gen: error: {re.escape(urdf)}: {re.escape(field)}: \S")
        self.assertNotIn("Traceback", proc.stderr)
        for w in words:
            self.assertIn(w, proc.stderr)
        self.assertFalse(os.path.exists(out), "no model file may be written")

    def test_valid_part_imports_and_generates(self):
        urdf, out, proc = self.import_urdf("base", "l2")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        gen = self.run_model_gen("generate", out, "-o", self.out)
        self.assertEqual(gen.returncode, 0, gen.stderr)
        self.assertTrue(os.path.isfile(os.path.join(self.out, "two_link.hpp")))

    def test_unknown_tip_link(self):
        self.assert_urdf_error("base", "hand", "--tip", "hand")

    def test_unknown_root_link(self):
        self.assert_urdf_error("world", "l2", "--root", "world")

    def test_root_not_an_ancestor(self):
        self.assert_urdf_error("l2", "l1", "--root", "not an ancestor")

    def test_prismatic_joint(self):
        self.assert_urdf_error("base", "l3", "joint slide", "prismatic")

    def import_text(self, urdf_text, stem, out=None):
        """import-urdf of `urdf_text` (base -> l2) into `out` (default TMP/<stem>.yaml)."""
        urdf = self.write(f"{stem}.urdf", urdf_text)
        out = out or os.path.join(self.tmp, f"{stem}.yaml")
        return urdf, out, self.run_model_gen("import-urdf", urdf, "--root", "base", "--tip", "l2", "-o", out)

    def assert_bad_urdf(self, urdf_text, field, *words):
        urdf, out, proc = self.import_text(urdf_text, "bad")
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertRegex(proc.stderr.strip(), rf"^model_gen: error: {re.escape(urdf)}: {re.escape(field)}: \S")
        for w in words:
            self.assertIn(w, proc.stderr)
        self.assertFalse(os.path.exists(out))

    def test_values_that_are_not_numbers(self):
        # These raised ValueError / TypeError (a traceback) before.
        self.assert_bad_urdf(URDF.replace('lower="-1" upper="1" velocity="1"', 'lower="abc" upper="1" velocity="1"', 1),
                             "joint j1.limit.lower", "abc")
        self.assert_bad_urdf(URDF.replace('lower="-1" upper="1" velocity="1"', 'lower="-1" upper="1" velocity="fast"', 1),
                             "joint j1.limit.velocity", "fast")
        sphere = '<link name="l1"><collision><geometry><sphere RADIUS/></geometry></collision></link>'
        for attr, shown in (("", "None"), ('radius="big"', "big")):
            self.assert_bad_urdf(URDF.replace('<link name="l1"/>', sphere.replace("RADIUS", attr)),
                                 "link l1.collision.sphere.radius", shown)

    def test_mimic_joint(self):
        self.assert_bad_urdf(URDF.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 1 0"/><mimic joint="j1"/>'),
                             "joint j2", "mimic")

    def test_cycle(self):
        # l1 -> l2 -> l1: looped forever before.
        cyc = URDF.replace('<parent link="base"/><child link="l1"/>', '<parent link="l2"/><child link="l1"/>')
        _, _, proc = self.import_text(cyc, "cycle")
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn("cycle", proc.stderr)

    def test_output_into_a_missing_directory(self):
        _, _, proc = self.import_text(URDF, "two_link", os.path.join(self.tmp, "no", "such", "dir.yaml"))
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn("cannot write", proc.stderr)

    def test_names_stay_one_yaml_value(self):
        # An unquoted "j1 #x" became "j1" (the rest a YAML comment); quoted, generate sees the
        # whole name and refuses it.
        _, out, proc = self.import_text(URDF.replace('name="j1"', 'name="j1 #x"'), "hash")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        gen = self.run_model_gen("generate", out, "-o", self.out)
        self.assertEqual(gen.returncode, 2, gen.stderr)
        self.assertIn("j1 #x", gen.stderr)

    def test_a_line_break_in_the_path_stays_in_the_comment(self):
        # The header comment named the URDF path verbatim: a path with a line break in it wrote
        # a YAML line of its own ("evil: 1" became a top-level field of the model file).
        _, out, proc = self.import_text(URDF, "x\nevil: 1", os.path.join(self.tmp, "model.yaml"))
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(out, encoding="utf-8") as f:
            text = f.read()
        import yaml  # the generator's own dependency

        self.assertNotIn("evil", yaml.safe_load(text))
        self.assertIn("\\nevil: 1", text.splitlines()[0])

    def test_small_numbers_round_trip(self):
        # 5e-05 is text to a YAML 1.1 reader: the importer writes 5.0e-05.
        _, out, proc = self.import_text(URDF.replace('<origin xyz="0 0 0.2"', '<origin xyz="0 0.00005 0.2"'), "small")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(out, encoding="utf-8") as f:
            text = f.read()
        self.assertIn("5.0e-05", text)
        import yaml  # the generator's own dependency

        origins = [j["origin"]["xyz"] for j in yaml.safe_load(text)["joints"]]
        self.assertTrue(all(isinstance(x, float) for xyz in origins for x in xyz), origins)
        gen = self.run_model_gen("generate", out, "-o", self.out)
        self.assertEqual(gen.returncode, 0, gen.stderr)

    def test_malformed_xml(self):
        urdf = self.write("broken.urdf", "<robot name='x'><link name='a'></robot>")
        proc = self.run_model_gen("import-urdf", urdf, "--root", "a", "--tip", "a", "-o",
                                  os.path.join(self.tmp, "x.yaml"))
        self.assertEqual(proc.returncode, 2)
        self.assertIn(urdf, proc.stderr)
        self.assertNotIn("Traceback", proc.stderr)


class CommandLine(_GeneratorCase):
    """The same contract through a real `python3 -m model_gen` process: its exit status is 2."""

    def run_model_gen(self, *args):
        env = dict(os.environ, PYTHONPATH=REPO, PYTHONDONTWRITEBYTECODE="1")
        return subprocess.run([sys.executable, "-m", "model_gen", *args],
                              cwd=self.tmp, env=env, capture_output=True, text=True, timeout=60)

    def test_valid_model_exits_0(self):
        path, proc = self.generate(VALID)
        self.assertEqual(proc.returncode, 0, proc.stderr)

    def test_malformed_model_exits_2(self):
        text = replace_once(VALID, "    min: -2\n", "    min: 3\n")
        self.assert_model_error(text, "joints[1].min", line_of(text, "min: 3"), "min")

if __name__ == "__main__":
    unittest.main()
