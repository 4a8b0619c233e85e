// Task error of the CFIK solver (errata, "Task error"): e = [p_T - p_E ; log(R_T R_E^T)] in B,
// and the input checks on a target. Real-time safe: yes.
#pragma once

#include <cmath>

#include "cfik/types.hpp"

namespace cfik::solver_detail {

/// Rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix. Goes through a unit
/// quaternion (Shepperd's branch choice), so it stays accurate near 0 and near pi.
template <typename S>
inline Vec3<S> rotation_log(const Mat3<S>& R) noexcept {
  const S t = R(0, 0) + R(1, 1) + R(2, 2);
  S w, x, y, z;
  if (t >= R(0, 0) && t >= R(1, 1) && t >= R(2, 2)) {
    const S r = std::sqrt(S(1) + t);
    const S s = S(0.5) / r;
    w = S(0.5) * r;
    x = (R(2, 1) - R(1, 2)) * s;
    y = (R(0, 2) - R(2, 0)) * s;
    z = (R(1, 0) - R(0, 1)) * s;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const S r = std::sqrt(S(1) + R(0, 0) - R(1, 1) - R(2, 2));
    const S s = S(0.5) / r;
    x = S(0.5) * r;
    w = (R(2, 1) - R(1, 2)) * s;
    y = (R(0, 1) + R(1, 0)) * s;
    z = (R(0, 2) + R(2, 0)) * s;
  } else if (R(1, 1) >= R(2, 2)) {
    const S r = std::sqrt(S(1) + R(1, 1) - R(0, 0) - R(2, 2));
    const S s = S(0.5) / r;
    y = S(0.5) * r;
    w = (R(0, 2) - R(2, 0)) * s;
    x = (R(0, 1) + R(1, 0)) * s;
    z = (R(1, 2) + R(2, 1)) * s;
  } else {
    const S r = std::sqrt(S(1) + R(2, 2) - R(0, 0) - R(1, 1));
    const S s = S(0.5) / r;
    z = S(0.5) * r;
    w = (R(1, 0) - R(0, 1)) * s;
    x = (R(0, 2) + R(2, 0)) * s;
    y = (R(1, 2) + R(2, 1)) * s;
  }
  if (w < S(0)) {
    w = -w;
    x = -x;
    y = -y;
    z = -z;
  }
  const S vn = std::sqrt(x * x + y * y + z * z);
  // angle = 2 atan2(|v|, w); rotation vector = angle * v / |v| (-> 2 v / w as |v| -> 0).
  const S k = vn > S(1e-12) ? S(2) * std::atan2(vn, w) / vn : S(2) / w;
  return Vec3<S>(k * x, k * y, k * z);
}

/// e = [p_T - p_E ; log(R_T R_E^T)]; position only (3 rows used) in position mode.
template <typename S>
inline void pose_error(const Pose<S>& X_BT, const Mat3<S>& R_BE, const Vec3<S>& p_BE, bool with_rotation,
                       Eigen::Matrix<S, 6, 1>& e) noexcept {
  e.template head<3>() = X_BT.p - p_BE;
  if (with_rotation) {
    const Mat3<S> R_err = X_BT.R * R_BE.transpose();
    e.template tail<3>() = rotation_log(R_err);
  } else {
    e.template tail<3>().setZero();
  }
}

template <typename S, int R, int C>
inline bool all_finite(const Eigen::Matrix<S, R, C>& m) noexcept {
  for (int i = 0; i < m.size(); ++i) {
    if (!std::isfinite(m.data()[i])) return false;
  }
  return true;
}

/// R^T R = I within tol (max abs entry) and det(R) > 0.
template <typename S>
inline bool is_rotation(const Mat3<S>& R, S tol) noexcept {
  if (!all_finite(R)) return false;
  const Mat3<S> d = R.transpose() * R - Mat3<S>::Identity();
  return d.cwiseAbs().maxCoeff() <= tol && R.determinant() > S(0);
}

}  // namespace cfik::solver_detail
