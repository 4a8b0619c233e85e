"""Every convention as one chain: frame_i = frame_{i-1} * Pre_i * Rot(k_i, q_i + offset_i) * Post_i.

The local transform of joint i is linear in (1, cos q_i, sin q_i):
    L_i(q) = Pre * (K0 + cos(q + o) Kc + sin(q + o) Ks) * Post,
with K0 = k k^T, Kc = I - k k^T, Ks = [k]x. The offset o is folded into the coefficients, so
the generated code evaluates cos q_i and sin q_i only and the constants do the rest.
"""

import math
from dataclasses import dataclass
from typing import List

from .linalg import Transform, identity, mat_add, mat_mul, mat_vec, outer, scale, skew, vec_add


@dataclass
class LinearForm3x4:
    """Coefficient matrices of L = A0 + c Ac + s As (rotation) and t = t0 + c tc + s ts."""

    r0: List[List[float]]
    rc: List[List[float]]
    rs: List[List[float]]
    t0: List[float]
    tc: List[float]
    ts: List[float]


@dataclass
class ChainJoint:
    pre: Transform  # from frame i-1 to the joint's axis frame
    axis: List[float]  # unit axis in the axis frame
    post: Transform  # from the rotated axis frame to frame i
    offset: float
    local: LinearForm3x4


def _linear_form(pre, axis, post, offset):
    k = axis
    k0 = outer(k, k)
    kc = mat_add(identity(), scale(k0, -1.0))
    ks = skew(k)
    co, so = math.cos(offset), math.sin(offset)
    # cos(q+o) = c co - s so; sin(q+o) = s co + c so.
    kc_q = mat_add(scale(kc, co), scale(ks, so))
    ks_q = mat_add(scale(kc, -so), scale(ks, co))

    def through(m):
        return mat_mul(pre.r, mat_mul(m, post.r)), mat_vec(pre.r, mat_vec(m, post.p))

    r0, t0 = through(k0)
    rc, tc = through(kc_q)
    rs, ts = through(ks_q)
    return LinearForm3x4(r0, rc, rs, vec_add(t0, pre.p), tc, ts)


def build(model):
    """Returns (X_B0, [ChainJoint], X_NE) for an arm model."""
    base = Transform.from_pose(model.base.xyz, model.base.rpy)
    joints = []
    for j in model.joints:
        if model.convention == "standard":
            pre = Transform()
            post = Transform.trans(0.0, 0.0, j.d) * Transform.trans(j.a, 0.0, 0.0) * Transform.rx(j.alpha)
            axis = [0.0, 0.0, 1.0]
        elif model.convention == "modified":
            pre = Transform.rx(j.alpha) * Transform.trans(j.a, 0.0, 0.0)
            post = Transform.trans(0.0, 0.0, j.d)
            axis = [0.0, 0.0, 1.0]
        else:
            pre = Transform.from_pose(j.origin.xyz, j.origin.rpy)
            post = Transform()
            axis = list(j.axis)
        joints.append(ChainJoint(pre, axis, post, j.offset, _linear_form(pre, axis, post, j.offset)))
    tool = Transform()
    if model.tool:
        t = model.tools[model.tool]
        tool = Transform.from_pose(t.xyz, t.rpy)
    return base, joints, tool
