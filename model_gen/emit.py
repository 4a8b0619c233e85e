"""Renders a validated model into a self-contained C++ header (Eigen + standard library only)."""

import os

import jinja2

from . import __version__, chain
from .errors import ModelError
from .linalg import mat_vec
from .symbolic import Emitter, Poly, literal

_TEMPLATES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "templates")


def _const_matrix(m):
    return [[Poly.const(x) for x in row] for row in m]


def _frames_body(model):
    """The statements of link_frames(q, f): every link frame, axis and the end-effector."""
    base, joints, tool = chain.build(model)
    em = Emitter()
    # sin and cos of every joint angle in one call, padded to an even count so that the
    # vectorised loop of detail::sincos (two doubles per SSE2 / NEON register) has no remainder.
    n = len(joints)
    n_pad = n + n % 2
    lanes = [f"q[{i}]" for i in range(n)] + ["S(0)"] * (n_pad - n)
    em.raw(f"const std::array<S, {n_pad}> q_all = {{{', '.join(lanes)}}};")
    em.raw(f"std::array<S, {n_pad}> sin_q;")
    em.raw(f"std::array<S, {n_pad}> cos_q;")
    em.raw("detail::sincos(q_all, sin_q, cos_q);")
    r_prev = _const_matrix(base.r)
    p_prev = [Poly.const(x) for x in base.p]
    writes = []

    def write_frame(k, r, p):
        for a in range(3):
            for b in range(3):
                writes.append(f"f.R_BL[{k}]({a}, {b}) = {r[a][b].code()};")
        for a in range(3):
            writes.append(f"f.p_BL[{k}]({a}) = {p[a].code()};")

    write_frame(0, r_prev, p_prev)
    for i, j in enumerate(joints, start=1):
        # Joint axis and a point on it, in B: R_{i-1} Pre_R k and p_{i-1} + R_{i-1} Pre_p.
        k_pre = mat_vec(j.pre.r, j.axis)
        for a in range(3):
            w = Poly()
            o = p_prev[a]
            for b in range(3):
                w = w + r_prev[a][b].scaled(k_pre[b])
                o = o + r_prev[a][b].scaled(j.pre.p[b])
            writes.append(f"f.w_BJ[{i - 1}]({a}) = {w.code()};")
            writes.append(f"f.p_BJ[{i - 1}]({a}) = {o.code()};")
        em.raw(f"const S c{i} = cos_q[{i - 1}];")
        em.raw(f"const S s{i} = sin_q[{i - 1}];")
        c, s = Poly.var(f"c{i}"), Poly.var(f"s{i}")
        lf = j.local
        lr = [[em.bind(f"L{i}_{a}{b}", Poly.const(lf.r0[a][b]) + c.scaled(lf.rc[a][b]) + s.scaled(lf.rs[a][b]))
               for b in range(3)] for a in range(3)]
        lt = [em.bind(f"t{i}_{a}", Poly.const(lf.t0[a]) + c.scaled(lf.tc[a]) + s.scaled(lf.ts[a])) for a in range(3)]
        r_new = [[None] * 3 for _ in range(3)]
        p_new = [None] * 3
        for a in range(3):
            for b in range(3):
                acc = Poly()
                for k in range(3):
                    acc = acc + r_prev[a][k] * lr[k][b]
                r_new[a][b] = em.bind(f"R{i}_{a}{b}", acc)
            acc = p_prev[a]
            for k in range(3):
                acc = acc + r_prev[a][k] * lt[k]
            p_new[a] = em.bind(f"p{i}_{a}", acc)
        write_frame(i, r_new, p_new)
        r_prev, p_prev = r_new, p_new
    # End-effector: frame n times the tool.
    for a in range(3):
        for b in range(3):
            acc = Poly()
            for k in range(3):
                acc = acc + r_prev[a][k].scaled(tool.r[k][b])
            writes.append(f"f.R_BE({a}, {b}) = {acc.code()};")
        acc = p_prev[a]
        for k in range(3):
            acc = acc + r_prev[a][k].scaled(tool.p[k])
        writes.append(f"f.p_BE({a}) = {acc.code()};")
    return em.lines + writes, (base, joints, tool)


def _point_expr(link, at):
    """Eigen expression of a point fixed to `link` at `at` (frame coordinates), from Frames f."""
    terms = [f"f.p_BL[{link}]"]
    for axis, x in enumerate(at):
        if abs(x) > 1e-15:
            terms.append(f"{literal(x)} * f.R_BL[{link}].col({axis})")
    return " + ".join(terms)


def _mat4_rowmajor(t):
    rows = [list(t.r[i]) + [t.p[i]] for i in range(3)] + [[0.0, 0.0, 0.0, 1.0]]
    return [x for row in rows for x in row]


def _cpp_double(x):
    return repr(float(x))


def _cpp_string(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _comment(s):
    return " ".join(s.split())


def render(model):
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(_TEMPLATES),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["d"] = _cpp_double
    env.filters["str"] = _cpp_string
    env.filters["comment"] = _comment
    ctx = {
        "m": model,
        "version": __version__,
        "file": os.path.basename(model.path),
    }
    if model.kind == "arm":
        body, (base, joints, tool) = _frames_body(model)
        ctx["frames_body"] = body
        ctx["X_B0"] = _mat4_rowmajor(base)
        ctx["X_NE"] = _mat4_rowmajor(tool)
        ctx["point_expr"] = _point_expr
        ctx["tools"] = {name: _mat4_rowmajor(chain.Transform.from_pose(t.xyz, t.rpy))
                        for name, t in model.tools.items()}
        return env.get_template("arm.hpp.j2").render(**ctx)
    return env.get_template("body.hpp.j2").render(**ctx)


def write(model, out_dir):
    """Renders and writes DIR/<name>.hpp; raises ModelError when it cannot be written."""
    return write_text(model, render(model), out_dir)


def write_text(model, text, out_dir):
    """Writes the rendered `text` as DIR/<name>.hpp (through a temporary file, so a reader
    never sees half a header); raises ModelError when it cannot be written."""
    path = os.path.join(out_dir, f"{model.name}.hpp")
    tmp = path + ".tmp"
    try:
        os.makedirs(out_dir, exist_ok=True)
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as exc:
        raise ModelError(out_dir, None, "output", f"cannot write {path}: {exc.strerror or exc}") from None
    return path
