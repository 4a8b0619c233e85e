"""Validates a model file into plain Python data. Every error names file, line and field."""

import hashlib
import math
import re
from dataclasses import dataclass, field
from typing import Dict, List, Optional

from . import yaml_nodes
from .errors import ModelError

CONVENTIONS = ("standard", "modified", "chain")
KINDS = ("arm", "body")
# \Z, not $: "$" also matches before a final newline, which would then reach the header.
_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*\Z")
# The model's name is a bare namespace (the other names get prefixes such as k_ or spheres_):
# lower case, so that it can meet none of the header's own type names (Chain, Frames,
# JointVector, the template parameter S, ...) and no upper-case macro (NULL, __LINE__).
_MODEL_NAME = re.compile(r"^[a-z][a-z0-9_]*\Z")
# Lower-case names that are macros in C/C++ headers or in GCC's GNU modes.
_LOWER_CASE_MACROS = frozenset(
    "assert errno stdin stdout stderr offsetof setjmp va_arg va_copy va_end va_start linux unix i386".split()
)
# Identifiers become C++ names: none may be a keyword. The model's name is its namespace, which
# holds these namespaces of its own.
_CPP_KEYWORDS = frozenset(
    "alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t char32_t class "
    "compl concept const consteval constexpr constinit const_cast continue co_await co_return co_yield decltype "
    "default delete do double dynamic_cast else enum explicit export extern false float for friend goto if inline "
    "int long mutable namespace new noexcept not not_eq nullptr operator or or_eq private protected public register "
    "reinterpret_cast requires return short signed sizeof static static_assert static_cast struct switch template "
    "this thread_local throw true try typedef typeid typename union unsigned using virtual void volatile wchar_t "
    "while xor xor_eq".split()
)
_RESERVED_MODEL_NAMES = frozenset({"points", "tools", "detail", "Chain", "Body", "std", "Eigen", "cfik", "model"})
# Numbers beyond this are not lengths (m), angles (rad) or speeds (rad/s) of a robot: they only
# overflow the generated arithmetic.
_MAX_MAGNITUDE = 1e6
# Free text goes into C++ comments and strings: one printable line, no backslash (a trailing
# one would continue a // comment onto the next line of the header).
_BAD_TEXT = re.compile(r"[\x00-\x08\x0b-\x1f\x7f\\]")
_PI_EXPR = re.compile(r"^\s*([+-]?)\s*(?:(\d+(?:\.\d+)?)\s*\*\s*)?pi\s*(?:/\s*(\d+(?:\.\d+)?))?\s*$")


def _is_identifier(s):
    # A leading _ or a __ anywhere is reserved to the implementation in C++ (and the header
    # prefixes names with k_, so a leading _ would make a __).
    return bool(_IDENT.match(s)) and s not in _CPP_KEYWORDS and not s.startswith("_") and "__" not in s


@dataclass
class Pose:
    xyz: List[float]
    rpy: List[float]


@dataclass
class Joint:
    name: str
    q_min: float
    q_max: float
    v_max: float
    offset: float
    a: float = 0.0
    alpha: float = 0.0
    d: float = 0.0
    origin: Optional[Pose] = None
    axis: Optional[List[float]] = None
    source: str = ""


@dataclass
class Sphere:
    name: str
    link: int
    centre: List[float]
    radius: float


@dataclass
class SphereSet:
    name: str
    spheres: List[Sphere]
    source: str = ""


@dataclass
class Point:
    name: str
    link: int
    at: List[float]
    source: str = ""


@dataclass
class Model:
    path: str
    sha256: str
    name: str
    kind: str
    description: str = ""
    convention: str = ""
    base: Pose = field(default_factory=lambda: Pose([0.0] * 3, [0.0] * 3))
    joints: List[Joint] = field(default_factory=list)
    tools: Dict[str, Pose] = field(default_factory=dict)
    tool: str = ""
    points: List[Point] = field(default_factory=list)
    sphere_sets: List[SphereSet] = field(default_factory=list)
    frame: str = ""
    placement: str = ""
    sources: Dict[str, str] = field(default_factory=dict)

    @property
    def dof(self):
        return len(self.joints)


class _Reader:
    """Typed access to Nodes; raises ModelError with the node's line and field."""

    def __init__(self, path):
        self.path = path
        self.used = {}  # id(mapping Node) -> the keys get() read from it
        self.named = set()  # ids of mappings read whole with entries()

    def fail(self, node, message, field_name=None):
        raise ModelError(self.path, node.line if node else None, field_name or node.field, message)

    def mapping(self, node):
        if not isinstance(node.value, dict):
            self.fail(node, "expected a mapping")
        return node.value

    def entries(self, node):
        """The items of a mapping whose keys are names (sets, tools, points, sources)."""
        self.named.add(id(node))
        return self.mapping(node).items()

    def check_no_unknown(self, node):
        """Every key of every mapping was read (or is a name): a typo is an error, not a default."""
        if isinstance(node.value, dict):
            used = self.used.get(id(node), set())
            for key, child in node.value.items():
                if id(node) not in self.named and key not in used:
                    self.fail(child, "unknown field")
                self.check_no_unknown(child)
        elif isinstance(node.value, list):
            for child in node.value:
                self.check_no_unknown(child)

    def sequence(self, node, length=None):
        if not isinstance(node.value, list):
            self.fail(node, "expected a list")
        if length is not None and len(node.value) != length:
            self.fail(node, f"expected {length} entries, got {len(node.value)}")
        return node.value

    def get(self, parent, key, required=True):
        m = self.mapping(parent)
        self.used.setdefault(id(parent), set()).add(key)
        if key not in m:
            if required:
                where = f"{parent.field}.{key}" if parent.field else key
                self.fail(parent, "missing required field", where)
            return None
        return m[key]

    def text(self, node, multiline=False):
        if not isinstance(node.value, str):
            self.fail(node, "expected text")
        # Not stripped first: a leading or trailing line break would end a // comment or a
        # string literal in the header just as one in the middle does.
        bad = _BAD_TEXT.search(node.value) or (not multiline and "\n" in node.value)
        if bad:
            self.fail(node, "text must not contain backslashes or control characters" + ("" if multiline else " or line breaks"))
        return node.value

    def name(self, node, key):
        """A mapping key that becomes a C++ name (a set, tool or point)."""
        if not isinstance(key, str) or not _is_identifier(key):
            self.fail(node, f"{key!r} is not a C++ identifier (or is a keyword, or reserved: a leading _ or a __)")
        return key

    def ident(self, node):
        s = self.text(node)
        if not _is_identifier(s):
            self.fail(node, f"{s!r} is not a C++ identifier (or is a keyword, or reserved: a leading _ or a __)")
        return s

    def number(self, node, angle=False):
        v = node.value
        if isinstance(v, bool) or v is None:
            self.fail(node, f"expected a number, got '{v}'")
        if isinstance(v, (int, float)):
            if isinstance(v, float) and not math.isfinite(v):
                self.fail(node, "expected a finite number")
            if abs(v) > _MAX_MAGNITUDE:
                self.fail(node, f"out of range (|value| <= {_MAX_MAGNITUDE:g})")
            return float(v)
        if angle and isinstance(v, str):
            m = _PI_EXPR.match(v)
            if m:
                sign = -1.0 if m.group(1) == "-" else 1.0
                num = float(m.group(2)) if m.group(2) else 1.0
                den = float(m.group(3)) if m.group(3) else 1.0
                if den == 0:
                    self.fail(node, "division by zero")
                if not abs(num * math.pi / den) <= _MAX_MAGNITUDE:
                    self.fail(node, f"out of range (|value| <= {_MAX_MAGNITUDE:g})")
                return sign * num * math.pi / den
        kind = "an angle (number or k*pi/m)" if angle else "a number"
        self.fail(node, f"expected {kind}, got '{v}'")

    def vector(self, node, length, angle=False):
        return [self.number(n, angle) for n in self.sequence(node, length)]

    def integer(self, node):
        v = node.value
        if isinstance(v, bool) or not isinstance(v, int):
            self.fail(node, f"expected an integer, got '{v}'")
        return v

    def source(self, node):
        s = self.get(node, "source", required=False)
        return self.text(s) if s is not None else ""

    def pose(self, node):
        self.mapping(node)
        self.source(node)  # a citation, checked as text; not generated
        xyz = self.get(node, "xyz", required=False)
        rpy = self.get(node, "rpy", required=False)
        return Pose(self.vector(xyz, 3) if xyz else [0.0] * 3, self.vector(rpy, 3, True) if rpy else [0.0] * 3)


def _joint(r, node, convention):
    r.mapping(node)
    name = r.ident(r.get(node, "name"))
    q_min = r.number(r.get(node, "min"), angle=True)
    q_max = r.number(r.get(node, "max"), angle=True)
    if q_min >= q_max:
        r.fail(r.get(node, "min"), f"min ({q_min}) must be < max ({q_max})")
    vmax_node = r.get(node, "vmax")
    v_max = r.number(vmax_node)
    if v_max <= 0:
        r.fail(vmax_node, "velocity limit must be > 0")
    off = r.get(node, "offset", required=False)
    j = Joint(name, q_min, q_max, v_max, r.number(off, True) if off else 0.0, source=r.source(node))
    if convention in ("standard", "modified"):
        j.a = r.number(r.get(node, "a"))
        j.alpha = r.number(r.get(node, "alpha"), angle=True)
        j.d = r.number(r.get(node, "d"))
    else:
        j.origin = r.pose(r.get(node, "origin"))
        axis_node = r.get(node, "axis")
        axis = r.vector(axis_node, 3)
        norm = math.sqrt(sum(x * x for x in axis))
        if norm < 1e-9:
            r.fail(axis_node, "joint axis is zero")
        if abs(norm - 1.0) > 1e-6:
            r.fail(axis_node, f"joint axis must be a unit vector (norm {norm})")
        # Within 1e-6 of unit length (what six printed decimals give): made exactly unit, so
        # that the joint rotations stay orthonormal.
        j.axis = [x / norm for x in axis]
    return j


def _sphere(r, node, index, set_name, kind, n_links):
    r.mapping(node)
    name_node = r.get(node, "name", required=False)
    name = r.ident(name_node) if name_node else f"{set_name}_{index}"
    if kind == "arm":
        link_node = r.get(node, "link")
        link = r.integer(link_node)
        if not 0 <= link <= n_links:
            r.fail(link_node, f"link {link} does not exist (the arm has links 0..{n_links})")
    else:
        if r.get(node, "link", required=False) is not None:
            r.fail(r.get(node, "link"), "a body has no links; omit 'link'")
        link = 0
    centre = r.vector(r.get(node, "centre"), 3)
    radius_node = r.get(node, "radius")
    radius = r.number(radius_node)
    if radius <= 0:
        r.fail(radius_node, f"radius must be > 0, got {radius}")
    return Sphere(name, link, centre, radius)


def _sphere_sets(r, node, kind, n_links):
    if not r.mapping(node):
        r.fail(node, "at least one sphere set is required")
    resolved = {}
    ordered = []
    for set_name, set_node in r.entries(node):
        r.name(set_node, set_name)
        r.mapping(set_node)
        spheres = []
        inc = r.get(set_node, "include", required=False)
        if inc is not None:
            for inc_node in r.sequence(inc):
                other = r.text(inc_node)
                if other not in resolved:
                    r.fail(inc_node, f"unknown sphere set '{other}' (include only sets defined above)")
                spheres.extend(resolved[other].spheres)
        own = r.get(set_node, "spheres", required=inc is None)
        if own is not None:
            for i, s_node in enumerate(r.sequence(own)):
                spheres.append(_sphere(r, s_node, i + 1, set_name, kind, n_links))
        exc = r.get(set_node, "exclude", required=False)
        if exc is not None:
            for exc_node in r.sequence(exc):
                name = r.text(exc_node)
                if name not in [s.name for s in spheres]:
                    r.fail(exc_node, f"exclude: no sphere named '{name}' in the included sets")
                spheres = [s for s in spheres if s.name != name]
        if not spheres:
            r.fail(set_node, "sphere set is empty")
        names = [s.name for s in spheres]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            r.fail(set_node, f"duplicate sphere names {sorted(dup)}")
        resolved[set_name] = SphereSet(set_name, spheres, r.source(set_node))
        ordered.append(resolved[set_name])
    return ordered


def load(path):
    """Loads and validates the model file at `path`. Raises ModelError."""
    root = yaml_nodes.load(path)  # first: it reports an unreadable file as a ModelError
    with open(path, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    r = _Reader(path)
    r.mapping(root)
    name_node = r.get(root, "name")
    name = r.ident(name_node)
    if not _MODEL_NAME.match(name):
        r.fail(name_node, f"'{name}' must be lower case: a-z, then a-z, 0-9 or _ (it is a namespace beside the header's own names)")
    if name in _RESERVED_MODEL_NAMES or name.startswith("spheres_") or name in _LOWER_CASE_MACROS:
        r.fail(name_node, f"'{name}' is reserved (a namespace the generated header uses, or a C/C++ macro)")
    kind_node = r.get(root, "kind")
    kind = r.text(kind_node)
    if kind not in KINDS:
        r.fail(kind_node, f"unknown kind '{kind}' (expected one of {', '.join(KINDS)})")
    m = Model(path=path, sha256=digest, name=name, kind=kind)
    desc = r.get(root, "description", required=False)
    m.description = r.text(desc, multiline=True).strip() if desc else ""
    src = r.get(root, "sources", required=False)
    if src is not None:
        m.sources = {r.name(v, k): r.text(v) for k, v in r.entries(src)}
    n_links = 0
    if kind == "arm":
        conv_node = r.get(root, "convention")
        m.convention = r.text(conv_node)
        if m.convention not in CONVENTIONS:
            r.fail(conv_node, f"unknown convention '{m.convention}' (expected one of {', '.join(CONVENTIONS)})")
        base = r.get(root, "base", required=False)
        if base is not None:
            m.base = r.pose(base)
        joints_node = r.get(root, "joints")
        m.joints = [_joint(r, j, m.convention) for j in r.sequence(joints_node)]
        if not m.joints:
            r.fail(joints_node, "an arm needs at least one joint")
        names = [j.name for j in m.joints]
        if len(set(names)) != len(names):
            r.fail(joints_node, "joint names must be unique")
        n_links = m.dof
        tools = r.get(root, "tools", required=False)
        if tools is not None:
            for tname, tnode in r.entries(tools):
                m.tools[r.name(tnode, tname)] = r.pose(tnode)
        tool = r.get(root, "tool", required=False)
        if tool is not None:
            m.tool = r.text(tool)
            if m.tool not in m.tools:
                r.fail(tool, f"tool '{m.tool}' is not defined under 'tools'")
    else:
        for key in ("joints", "convention"):
            if r.get(root, key, required=False) is not None:
                r.fail(r.get(root, key), "a body has no joints")
        fr = r.get(root, "frame", required=False)
        m.frame = r.text(fr) if fr else "body"
        pl = r.get(root, "placement", required=False)
        m.placement = r.text(pl, multiline=True).strip() if pl else ""
    pts = r.get(root, "points", required=False)
    if pts is not None and kind != "arm":
        r.fail(pts, "a body has no points (they are generated for arms only)")
    if pts is not None:
        for pname, pnode in r.entries(pts):
            r.name(pnode, pname)
            link_node = r.get(pnode, "link")
            link = r.integer(link_node)
            if not 0 <= link <= n_links:
                r.fail(link_node, f"link {link} does not exist (the arm has links 0..{n_links})")
            m.points.append(Point(str(pname), link, r.vector(r.get(pnode, "at"), 3), r.source(pnode)))
    m.sphere_sets = _sphere_sets(r, r.get(root, "sphere_sets"), kind, n_links)
    r.check_no_unknown(root)
    return m
