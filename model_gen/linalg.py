"""Tiny 3x3 / 3-vector helpers in pure Python (the generator must not need numpy)."""

import math


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def vec_add(a, b):
    return [a[i] + b[i] for i in range(3)]


def scale(m, s):
    return [[m[i][j] * s for j in range(3)] for i in range(3)]


def mat_add(a, b):
    return [[a[i][j] + b[i][j] for j in range(3)] for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def identity():
    return [[1.0 if i == j else 0.0 for j in range(3)] for i in range(3)]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def rpy_to_matrix(rpy):
    """URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return mat_mul(rot_z(rpy[2]), mat_mul(rot_y(rpy[1]), rot_x(rpy[0])))


def matrix_to_rpy(r):
    """Inverse of rpy_to_matrix (URDF convention).

    Yaw comes from the first column; roll and pitch then come from Rz(yaw)^T R = Ry(pitch)
    Rx(roll), whose entries used here are of order 1. Taking roll from R's own third row
    (cos(pitch) sin(roll), cos(pitch) cos(roll)) instead loses up to 1e-4 rad near pitch = pi/2,
    where those entries are tiny; this way whatever error yaw has, roll absorbs it, and at the
    lock itself (yaw undefined) the rotation still comes back exact.
    """
    yaw = math.atan2(r[1][0], r[0][0])
    c, s = math.cos(yaw), math.sin(yaw)
    # Rows of Rz(yaw)^T R that are needed: row 0 and row 1 (row 2 of R is unchanged).
    m00 = c * r[0][0] + s * r[1][0]
    m11 = -s * r[0][1] + c * r[1][1]
    m12 = -s * r[0][2] + c * r[1][2]
    pitch = math.atan2(-r[2][0], m00)
    roll = math.atan2(-m12, m11)
    return [roll, pitch, yaw]


def skew(k):
    return [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]]


def outer(a, b):
    return [[a[i] * b[j] for j in range(3)] for i in range(3)]


class Transform:
    """Rigid transform: x' = R x + p."""

    def __init__(self, r=None, p=None):
        self.r = r if r is not None else identity()
        self.p = p if p is not None else [0.0, 0.0, 0.0]

    def __mul__(self, other):
        return Transform(mat_mul(self.r, other.r), vec_add(mat_vec(self.r, other.p), self.p))

    @staticmethod
    def from_pose(xyz, rpy):
        return Transform(rpy_to_matrix(rpy), list(xyz))

    @staticmethod
    def trans(x, y, z):
        return Transform(identity(), [x, y, z])

    @staticmethod
    def rx(t):
        return Transform(rot_x(t))

    @staticmethod
    def rz(t):
        return Transform(rot_z(t))
