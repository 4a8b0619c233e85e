"""Imports a URDF chain (root link -> tip link) as a model file with convention `chain`.

Revolute and continuous joints become joints (origin = the accumulated fixed transforms since the
previous joint, then the joint's own origin); fixed joints after the last moving joint become
the tool. Sphere collision geometry on the chain's links becomes the sphere set
`urdf_collision`. The output is YAML that `generate` reads like any hand-written model.
"""

import json
import math
import xml.etree.ElementTree as ET

from .errors import ModelError
from .linalg import Transform, matrix_to_rpy


def _floats(text, n, path, what):
    try:
        vals = [float(x) for x in (text or "").split()]
    except ValueError:
        raise ModelError(path, None, what, f"expected {n} numbers, got '{text}'") from None
    if len(vals) != n or not all(math.isfinite(v) for v in vals):
        raise ModelError(path, None, what, f"expected {n} finite numbers, got '{text}'")
    return vals


def _float(text, path, what):
    try:
        v = float(text)
    except (TypeError, ValueError):
        raise ModelError(path, None, what, f"expected a number, got {text!r}") from None
    if not math.isfinite(v):
        raise ModelError(path, None, what, f"expected a finite number, got {text!r}")
    return v


def _q(text):
    """A YAML double-quoted string (JSON's is one): any URDF name stays one value, and
    `generate` then says whether it is a valid name."""
    return json.dumps(str(text))


def _origin(elem, path, what):
    o = elem.find("origin")
    if o is None:
        return Transform()
    xyz = _floats(o.get("xyz", "0 0 0"), 3, path, f"{what}.origin.xyz")
    rpy = _floats(o.get("rpy", "0 0 0"), 3, path, f"{what}.origin.rpy")
    return Transform.from_pose(xyz, rpy)


def _chain(root_el, root, tip, path):
    by_child = {}
    for j in root_el.findall("joint"):
        parent, child = j.find("parent"), j.find("child")
        if parent is None or child is None:
            raise ModelError(path, None, f"joint {j.get('name')}", "needs <parent> and <child>")
        by_child[child.get("link")] = j
    links = {l.get("name") for l in root_el.findall("link")}
    for name, what in ((root, "--root"), (tip, "--tip")):
        if name not in links:
            raise ModelError(path, None, what, f"no link named '{name}'")
    chain = []
    link = tip
    seen = {tip}
    while link != root:
        j = by_child.get(link)
        if j is None:
            raise ModelError(path, None, "--root", f"'{root}' is not an ancestor of '{tip}'")
        chain.append(j)
        link = j.find("parent").get("link")
        if link in seen:
            raise ModelError(path, None, "urdf", f"the joints form a cycle through link '{link}'")
        seen.add(link)
    chain.reverse()
    return chain


def _fmt(x):
    x = 0.0 if abs(x) < 1e-15 else x
    s = repr(round(x, 15))
    # YAML 1.1 readers (PyYAML) take 5e-05 for text: give every exponent form a dot.
    if "e" in s and "." not in s:
        s = s.replace("e", ".0e", 1)
    return s


def _vec(v):
    return "[" + ", ".join(_fmt(x) for x in v) + "]"


def import_chain(urdf_path, root, tip, out_path, name=None):
    try:
        tree = ET.parse(urdf_path)
    except (ET.ParseError, OSError) as exc:
        raise ModelError(urdf_path, None, "urdf", str(exc)) from None
    robot = tree.getroot()
    if robot.tag != "robot":
        raise ModelError(urdf_path, None, "urdf", "root element is not <robot>")
    name = name or robot.get("name", "robot").replace("-", "_")
    joints_xml = _chain(robot, root, tip, urdf_path)

    pending = Transform()  # fixed transforms not yet given to a joint
    link_frame = {root: (0, Transform())}  # link -> (frame index, pose of the link in that frame)
    joints = []
    for j in joints_xml:
        jname, jtype = j.get("name"), j.get("type")
        child = j.find("child").get("link")
        origin = _origin(j, urdf_path, f"joint {jname}")
        if jtype == "fixed":
            pending = pending * origin
            link_frame[child] = (len(joints), pending)
            continue
        if j.find("mimic") is not None:
            raise ModelError(urdf_path, None, f"joint {jname}", "<mimic> joints are not supported (it would become an independent joint)")
        if jtype not in ("revolute", "continuous"):
            raise ModelError(urdf_path, None, f"joint {jname}", f"type '{jtype}' is not supported (revolute, continuous, fixed)")
        axis_el = j.find("axis")
        axis = _floats(axis_el.get("xyz"), 3, urdf_path, f"joint {jname}.axis") if axis_el is not None else [1.0, 0.0, 0.0]
        norm = math.sqrt(sum(a * a for a in axis))
        if norm < 1e-12:
            raise ModelError(urdf_path, None, f"joint {jname}.axis", "zero axis")
        axis = [a / norm for a in axis]
        limit = j.find("limit")
        if limit is None or limit.get("velocity") is None:
            raise ModelError(urdf_path, None, f"joint {jname}.limit", "a velocity limit is required")
        if jtype == "continuous":
            lo, hi = -math.pi, math.pi
        else:
            if limit.get("lower") is None or limit.get("upper") is None:
                raise ModelError(urdf_path, None, f"joint {jname}.limit", "lower and upper are required")
            lo = _float(limit.get("lower"), urdf_path, f"joint {jname}.limit.lower")
            hi = _float(limit.get("upper"), urdf_path, f"joint {jname}.limit.upper")
        vmax = _float(limit.get("velocity"), urdf_path, f"joint {jname}.limit.velocity")
        full = pending * origin
        pending = Transform()
        joints.append((jname, full, axis, lo, hi, vmax, jtype))
        link_frame[child] = (len(joints), Transform())

    spheres = []
    for l in robot.findall("link"):
        if l.get("name") not in link_frame:
            continue
        frame, x_fl = link_frame[l.get("name")]
        for i, col in enumerate(l.findall("collision")):
            sph = col.find("geometry/sphere")
            if sph is None:
                continue
            c = (x_fl * _origin(col, urdf_path, f"link {l.get('name')}.collision")).p
            radius = _float(sph.get("radius"), urdf_path, f"link {l.get('name')}.collision.sphere.radius")
            spheres.append((f"{l.get('name')}_{i}", frame, c, radius))

    lines = [
        # Quoted like every other value: a path or link name with a line break in it would
        # otherwise end the comment and write a YAML line of its own.
        f"# Imported by 'python3 -m model_gen import-urdf' from {_q(urdf_path)}",
        f"# chain: {_q(root)} -> {_q(tip)}. Edit freely; add sphere sets that cover the links.",
        f"name: {_q(name)}",
        "kind: arm",
        "convention: chain",
        f"description: {_q(f'{name}, imported from a URDF ({root} -> {tip})')}",
        "sources:",
        f"  URDF: {_q(urdf_path)}",
        "joints:",
    ]
    for jname, full, axis, lo, hi, vmax, jtype in joints:
        rpy = matrix_to_rpy(full.r)
        lines.append(f"  - name: {_q(jname)}")
        lines.append(f"    origin: {{xyz: {_vec(full.p)}, rpy: {_vec(rpy)}}}")
        lines.append(f"    axis: {_vec(axis)}")
        lines.append(f"    min: {_fmt(lo)}")
        lines.append(f"    max: {_fmt(hi)}")
        lines.append(f"    vmax: {_fmt(vmax)}")
        note = " (continuous joint: limited to [-pi, pi])" if jtype == "continuous" else ""
        lines.append(f"    source: {_q(f'URDF joint {jname}{note}')}")
    lines.append("tools:")
    lines.append(f"  tip: {{xyz: {_vec(pending.p)}, rpy: {_vec(matrix_to_rpy(pending.r))}}}")
    lines.append("tool: tip")
    lines.append("sphere_sets:")
    if spheres:
        lines.append("  urdf_collision:")
        lines.append("    source: \"URDF <collision> spheres\"")
        lines.append("    spheres:")
        for sname, frame, c, r in spheres:
            lines.append(f"      - {{name: {_q(sname)}, link: {frame}, centre: {_vec(c)}, radius: {_fmt(r)}}}")
    else:
        lines.append("  # The URDF has no sphere collision geometry: this one sphere at the last link's")
        lines.append("  # origin is a placeholder, NOT a cover of the arm. Replace it before avoidance.")
        lines.append("  placeholder:")
        lines.append("    spheres:")
        lines.append(f"      - {{name: tip, link: {len(joints)}, centre: [0, 0, 0], radius: 0.05}}")
    try:
        with open(out_path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
    except OSError as exc:
        raise ModelError(out_path, None, "output", f"cannot write: {exc.strerror or exc}") from None
    return out_path
