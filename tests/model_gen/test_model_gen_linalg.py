"""model_gen/linalg.py's roll-pitch-yaw inverse, which import-urdf writes every origin with
(ctest: model_gen_linalg_py).

The reference is independent of the code under test: the rotation angle between R and
rpy_to_matrix(matrix_to_rpy(R)) from the trace and the skew part of their relative rotation, for
rotations drawn near and at the gimbal lock (pitch = +-pi/2), where the inverse used to lose up
to 4e-4 rad.

Standard library only:
    cd tests/model_gen && python3 -m unittest -v test_model_gen_linalg
"""

import math
import os
import random
import sys
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if REPO not in sys.path:
    sys.path.insert(0, REPO)

from model_gen.linalg import matrix_to_rpy, rpy_to_matrix  # noqa: E402


def axis_angle_rotation(axis, angle):
    """Rodrigues' formula, written out here so the reference does not use rpy at all."""
    n = math.sqrt(sum(a * a for a in axis))
    x, y, z = (a / n for a in axis)
    c, s, t = math.cos(angle), math.sin(angle), 1.0 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def angle_between(a, b):
    m = mul([[a[j][i] for j in range(3)] for i in range(3)], b)  # a^T b
    v = (m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1])
    return math.atan2(math.sqrt(sum(x * x for x in v)), m[0][0] + m[1][1] + m[2][2] - 1.0)


class MatrixToRpy(unittest.TestCase):
    def assert_round_trip(self, r, what):
        back = rpy_to_matrix(matrix_to_rpy(r))
        self.assertLess(angle_between(r, back), 1e-14, what)

    def test_near_and_at_the_gimbal_lock(self):
        rng = random.Random(7)
        down = [0.0, 1.0, 0.0]  # a rotation of +-pi/2 about y is the lock
        for band in (0.0, 1e-12, 1e-11, 1e-9, 1e-6, 1e-3):
            for _ in range(2000):
                pitch = rng.choice((-1.0, 1.0)) * (math.pi / 2 - rng.uniform(0.0, band))
                # A composed rotation, as import-urdf builds by multiplying origins.
                r = mul(axis_angle_rotation([0, 0, 1], rng.uniform(-math.pi, math.pi)),
                        mul(axis_angle_rotation(down, pitch),
                            axis_angle_rotation([1, 0, 0], rng.uniform(-math.pi, math.pi))))
                self.assert_round_trip(r, f"pitch {pitch!r}")

    def test_random_rotations(self):
        rng = random.Random(11)
        for _ in range(5000):
            axis = [rng.gauss(0.0, 1.0) for _ in range(3)]
            self.assert_round_trip(axis_angle_rotation(axis, rng.uniform(0.0, math.pi)), f"axis {axis}")

    def test_angles_come_back_away_from_the_lock(self):
        for rpy in ([0.1, 0.2, 0.3], [-2.5, -1.2, 3.0], [3.0, 1.5, -0.4]):
            for got, want in zip(matrix_to_rpy(rpy_to_matrix(rpy)), rpy):
                self.assertAlmostEqual(got, want, places=12)


if __name__ == "__main__":
    unittest.main()
