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
    """Inverse of rpy_to_matrix (URDF convention)."""
    pitch = math.atan2(-r[2][0], math.hypot(r[0][0], r[1][0]))
    if abs(math.cos(pitch)) < 1e-12:
        # Gimbal lock: put all of the rotation about z into yaw.
        return [0.0, pitch, math.atan2(-r[0][1], r[1][1])]
    return [math.atan2(r[2][1], r[2][2]), pitch, math.atan2(r[1][0], r[0][0])]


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
