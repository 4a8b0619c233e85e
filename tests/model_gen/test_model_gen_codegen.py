"""Structure of the generated code (ctest: model_gen_codegen_py).

Issue 2 asks for generated kinematics that exploit the model's constants: unrolled, no loops over
a runtime DH table, sin and cos once per joint (one batched detail::sincos call for all joints),
and a reproducible banner (generated, do not edit, the model file's hash, the generator version;
no dates, no absolute paths). This checks
the text of every arm header: the product models, the modified-DH test models and a URDF
import (convention `chain`).

Standard library only (plus the generator itself, imported from the repository):
    cd tests/model_gen && python3 -m unittest -v test_model_gen_codegen
"""

import glob
import hashlib
import os
import re
import sys
import tempfile
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if REPO not in sys.path:
    sys.path.insert(0, REPO)

import model_gen  # noqa: E402
from model_gen import emit, model, urdf  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PRODUCT_MODELS = sorted(glob.glob(os.path.join(REPO, "model_gen", "models", "*.yaml")))
TEST_MODELS = sorted(glob.glob(os.path.join(HERE, "data", "*.yaml")))
ALLOWED_INCLUDES = {"<array>", "<cmath>", "<cstddef>", "<cstdint>", "<cstring>", "<Eigen/Core>", "<Eigen/Geometry>"}


def function_body(text, signature_start):
    """The body of the one function whose declaration line starts with `signature_start`."""
    lines = text.splitlines()
    starts = [i for i, l in enumerate(lines) if l.startswith(signature_start)]
    if len(starts) != 1:
        raise AssertionError(f"expected one '{signature_start}...', found {len(starts)}")
    body = []
    for line in lines[starts[0] + 1:]:
        if line == "}":  # functions in the generated headers close at column 0
            return "\n".join(body)
        body.append(line)
    raise AssertionError(f"unterminated function '{signature_start}'")


def sphere_set_bodies(text, function):
    """Bodies of `function` (centres / jacobians) of every sphere set."""
    pattern = re.compile(rf"^inline void {function}\(const Frames<S>& f.*?\n(.*?)\n}}$", re.M | re.S)
    return pattern.findall(text)


class _Headers:
    """Every arm and body model rendered once, plus an imported URDF chain."""

    _cache = None

    @classmethod
    def get(cls):
        if cls._cache is None:
            cls._tmp = tempfile.TemporaryDirectory(prefix="model_gen_codegen_")
            imported = os.path.join(cls._tmp.name, "iiwa7_urdf.yaml")
            # A relative URDF path, as the build uses: the importer records the path it was given.
            urdf.import_chain(os.path.relpath(os.path.join(HERE, "data", "iiwa7.urdf")), "iiwa_link_0",
                              "iiwa_link_ee", imported, name="iiwa7_urdf")
            cls._cache = []
            for path in PRODUCT_MODELS + TEST_MODELS + [imported]:
                m = model.load(path)
                cls._cache.append((path, m, emit.render(m)))
        return cls._cache


class GeneratedCode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.headers = _Headers.get()
        cls.arms = [(p, m, t) for p, m, t in cls.headers if m.kind == "arm"]

    def test_every_kind_and_convention_is_covered(self):
        self.assertEqual({m.convention for _, m, _ in self.arms}, {"standard", "modified", "chain"})
        self.assertTrue(any(m.kind == "body" for _, m, _ in self.headers))

    def test_sin_and_cos_once_per_joint_in_link_frames(self):
        # One call of detail::sincos for all joints (padded to an even lane count), then each
        # c_i / s_i bound once from its lane; libm's sin/cos only in detail::sincos's fallback.
        for path, m, text in self.arms:
            with self.subTest(model=m.name):
                body = function_body(text, "inline void link_frames(")
                n_pad = m.dof + m.dof % 2
                lanes = [f"q[{i}]" for i in range(m.dof)] + ["S(0)"] * (n_pad - m.dof)
                self.assertIn(f"const std::array<S, {n_pad}> q_all = {{{', '.join(lanes)}}};", body)
                self.assertEqual(body.count("detail::sincos("), 1)
                self.assertIn("detail::sincos(q_all, sin_q, cos_q);", body)
                for i in range(m.dof):
                    self.assertEqual(body.count(f"cos_q[{i}]"), 1, f"cos_q[{i}]")
                    self.assertEqual(body.count(f"sin_q[{i}]"), 1, f"sin_q[{i}]")
                    self.assertIn(f"const S c{i + 1} = cos_q[{i}];", body)
                    self.assertIn(f"const S s{i + 1} = sin_q[{i}];", body)
                self.assertEqual(len(re.findall(r"\b(?:sin|cos)_q\[", body)), 2 * m.dof, "padding lanes unused")
                self.assertNotRegex(body, r"\bstd::(sin|cos|tan|atan2|sqrt)\(")
                # ... and libm's sin and cos once each in the whole header, in the fallback.
                sincos = function_body(text, "inline void sincos(")
                self.assertEqual(len(re.findall(r"\bstd::(?:sin|cos)\(", text)), 2)
                self.assertEqual(len(re.findall(r"\bstd::(?:sin|cos)\(", sincos)), 2)

    def test_detail_namespace_is_the_same_in_every_header(self):
        # tests/model_gen/sincos_test.cpp checks one copy (iiwa7's); the others must be identical.
        # Each copy lives in cfik::model::<name>::detail, so two headers in one translation unit
        # cannot clash.
        blocks = set()
        for path, m, text in self.arms:
            with self.subTest(model=m.name):
                match = re.search(r"^namespace detail \{\n.*?^\}  // namespace detail\n", text, re.M | re.S)
                self.assertIsNotNone(match)
                before = text[:match.start()]
                self.assertIn(f"namespace cfik::model::{m.name} {{", before)
                self.assertNotIn(f"}}  // namespace cfik::model::{m.name}", before)
                blocks.add(match.group(0))
        self.assertEqual(len(blocks), 1)

    def test_no_loops_over_a_dh_table(self):
        table = re.compile(r"\bk(DhA|DhAlpha|DhD|DhOffset|OriginXyz|OriginRpy|Axis|Offset|X_B0|X_NE)\b")
        for path, m, text in self.arms:
            with self.subTest(model=m.name):
                bodies = [function_body(text, "inline void link_frames("),
                          function_body(text, "inline void jacobian(const Frames<S>& f")]
                bodies += sphere_set_bodies(text, "centres") + sphere_set_bodies(text, "jacobians")
                self.assertEqual(len(bodies), 2 + 2 * len(m.sphere_sets))
                for body in bodies:
                    self.assertNotRegex(body, r"\b(for|while|do)\b", "generated bodies are unrolled")
                    self.assertNotRegex(body, table, "generated bodies do not read the constant tables")
                # The tables exist only as documentation constants: each name appears once, in
                # its declaration (and in Chain's aliases, which are not tables).
                for name in ("kDhA", "kDhAlpha", "kDhD", "kDhOffset", "kOriginXyz", "kOriginRpy", "kAxis"):
                    self.assertLessEqual(len(re.findall(rf"\b{name}\b", text)), 1, name)
                # Outside detail::sincos (loops over its N lanes only), the one loop of the header is
                # point_jacobian's, over the columns of a runtime link.
                sincos = function_body(text, "inline void sincos(")
                lane_loops = re.findall(r"\bfor \(([^)]*)\)", sincos)
                self.assertTrue(lane_loops)
                self.assertEqual(set(lane_loops), {"std::size_t i = 0; i < N; ++i"})
                loops = re.findall(r"\bfor \(", text.replace(sincos, ""))
                self.assertEqual(len(loops), 1)
                self.assertIn("for (int j = 0; j < kDof; ++j)",
                              function_body(text, "inline void point_jacobian("))

    def test_constants_are_folded(self):
        # alpha of 0 or +-pi/2 and zero a or d must not leave multiplications by 0 or 1 behind.
        trivial = re.compile(r"(\bS\((0|1)\) \*|\* S\((0|1)\)(?![.\d]))")
        for path, m, text in self.arms:
            with self.subTest(model=m.name):
                body = function_body(text, "inline void link_frames(")
                self.assertNotRegex(body, trivial)
                self.assertNotRegex(body, r"S\(-?0\.0\)|S\(1\.0\)|S\(-1\.0\)", "integral literals are printed as S(k)")

    def test_iiwa7_link_frames_is_small(self):
        # All of iiwa7's a are 0 and its alphas are +-pi/2 or 0: a rotation entry is at most a
        # two-term sum, so the whole of link_frames binds few locals. A regression in the constant
        # folding would show as a jump here.
        text = next(t for _, m, t in self.arms if m.name == "iiwa7")
        body = function_body(text, "inline void link_frames(")
        locals_ = re.findall(r"^\s*const S \w+ = ", body, re.M)
        self.assertLessEqual(len(locals_), 80, f"{len(locals_)} locals")
        for line in body.splitlines():
            if line.strip().startswith("const S R"):
                self.assertLessEqual(line.count(" + ") + line.count(" - "), 1, line)

    def test_self_contained_includes(self):
        for path, m, text in self.headers:
            with self.subTest(model=m.name):
                includes = set(re.findall(r"^#include (\S+)", text, re.M))
                self.assertTrue(includes <= ALLOWED_INCLUDES, includes - ALLOWED_INCLUDES)

    def test_namespace_and_interface_names(self):
        for path, m, text in self.arms:
            with self.subTest(model=m.name):
                self.assertIn(f"namespace cfik::model::{m.name} {{", text)
                self.assertIn(f"inline constexpr int kDof = {m.dof};", text)
                for decl in ("inline void ee_pose(const JointVector<S>& q, Eigen::Matrix<S, 4, 4>& X_BE)",
                             "inline void jacobian(const JointVector<S>& q, Jacobian<S>& J)",
                             "using Jacobian = Eigen::Matrix<S, 6, kDof>;",
                             "struct Chain {"):
                    self.assertIn(decl, text)


class Banner(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.headers = _Headers.get()

    def test_banner_names_generator_model_and_hash(self):
        for path, m, text in self.headers:
            with self.subTest(model=m.name):
                with open(path, "rb") as f:
                    sha = hashlib.sha256(f.read()).hexdigest()
                head = text.splitlines()[:4]
                self.assertEqual(head[0], "// GENERATED FILE - DO NOT EDIT.")
                self.assertEqual(head[1], f"// Generated by cfik model_gen {model_gen.__version__} from "
                                          f"{os.path.basename(path)}")
                self.assertEqual(head[2], f"// model sha256: {sha}")

    def test_reproducible(self):
        for path, m, text in self.headers:
            with self.subTest(model=m.name):
                self.assertEqual(emit.render(model.load(path)), text)
                self.assertNotRegex(text, r"\b(19|20)\d\d-[01]\d-[0-3]\d\b", "no dates")
                self.assertNotRegex(text, r"\d\d:\d\d:\d\d", "no times")

    def test_no_absolute_paths(self):
        # Paths of this checkout or of the scratch directory would make the header depend on where
        # it was generated. (Model files may cite documents by path in their `sources`; that text
        # is the model's, not the generator's.)
        roots = {REPO, tempfile.gettempdir()}
        for path, m, text in self.headers:
            with self.subTest(model=m.name):
                for root in roots:
                    self.assertNotIn(root + os.sep, text)

    def test_golden_header_is_the_generated_one(self):
        # The same check as the ctest model_gen_golden_iiwa7, from Python.
        golden = os.path.join(HERE, "golden", "iiwa7.hpp")
        text = next(t for p, m, t in self.headers if m.name == "iiwa7")
        with open(golden, encoding="utf-8") as f:
            self.assertEqual(f.read(), text, "update with: cp build/release/generated/cfik/model/iiwa7.hpp "
                                             "tests/model_gen/golden/")


if __name__ == "__main__":
    unittest.main()
