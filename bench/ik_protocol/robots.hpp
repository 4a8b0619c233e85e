// The two arms of the protocol, as traits over their generated model headers, and the strict
// 6-D pose error every solver is judged by (computed here with the generated FK, independently
// of what any solver reports).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstring>

#include "cfik/model/baxter_right.hpp"
#include "cfik/model/iiwa7.hpp"

namespace cfik::bench {

// One traits struct per arm: the chain type, the sphere set used by cfik in the protocol
// (compact), the DH constants for building the KDL peer, and the FK used for evaluation
// (fk: real-time safe, yes).
#define CFIK_BENCH_ROBOT(Traits, ns, label)                                              \
  struct Traits {                                                                        \
    using Chain = ::cfik::model::ns::Chain;                                              \
    using Compact = ::cfik::model::ns::spheres_compact::Set;                             \
    using Dense = ::cfik::model::ns::spheres_dense::Set;                                 \
    static constexpr int kDof = ::cfik::model::ns::kDof;                                 \
    using Q = Eigen::Matrix<double, kDof, 1>;                                            \
    static constexpr const char* kLabel = label;                                         \
    static constexpr const char* kConvention = ::cfik::model::ns::kConvention;           \
    static constexpr const auto& kQMin = ::cfik::model::ns::kQMin;                       \
    static constexpr const auto& kQMax = ::cfik::model::ns::kQMax;                       \
    static constexpr const auto& kDhA = ::cfik::model::ns::kDhA;                         \
    static constexpr const auto& kDhAlpha = ::cfik::model::ns::kDhAlpha;                 \
    static constexpr const auto& kDhD = ::cfik::model::ns::kDhD;                         \
    static constexpr const auto& kDhOffset = ::cfik::model::ns::kDhOffset;               \
    static constexpr const auto& kX_B0 = ::cfik::model::ns::kX_B0;                       \
    static constexpr const auto& kX_NE = ::cfik::model::ns::kX_NE;                       \
    static void fk(const Q& q, Eigen::Matrix4d& X_BE) noexcept {                         \
      ::cfik::model::ns::ee_pose(q, X_BE);                                               \
    }                                                                                    \
  }

CFIK_BENCH_ROBOT(Iiwa7, iiwa7, "iiwa7");
CFIK_BENCH_ROBOT(BaxterRight, baxter_right, "baxter_right");
#undef CFIK_BENCH_ROBOT

/// The protocol's error: e = [p_T - p_E; rotation vector of R_T R_E^T], both in B. Real-time
/// safe: yes (fixed-size Eigen).
inline Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Matrix4d& X_BT,
                                              const Eigen::Matrix4d& X_BE) noexcept {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = X_BT.topRightCorner<3, 1>() - X_BE.topRightCorner<3, 1>();
  const Eigen::Matrix3d R = X_BT.topLeftCorner<3, 3>() * X_BE.topLeftCorner<3, 3>().transpose();
  const Eigen::AngleAxisd aa(R);
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

/// True when every joint is finite and inside [kQMin, kQMax] (no tolerance). Real-time safe: yes.
template <class R>
bool inside_limits(const typename R::Q& q) noexcept {
  for (int j = 0; j < R::kDof; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (!std::isfinite(q[j]) || q[j] < R::kQMin[u] || q[j] > R::kQMax[u]) return false;
  }
  return true;
}

/// The strict success test: q inside the limits and ||e||_2 <= tol, judged with the generated FK.
/// Real-time safe: yes.
template <class R>
bool strict_success(const typename R::Q& q, const Eigen::Matrix4d& X_BT, double tol,
                    double* err_out = nullptr) noexcept {
  if (!inside_limits<R>(q)) {
    if (err_out) *err_out = INFINITY;
    return false;
  }
  Eigen::Matrix4d X_BE;
  R::fk(q, X_BE);
  const double err = pose_error(X_BT, X_BE).norm();
  if (err_out) *err_out = err;
  return err <= tol;
}

/// Row-major 4x4 constant -> Eigen. Real-time safe: yes.
inline Eigen::Matrix4d to_matrix(const std::array<double, 16>& m) noexcept {
  Eigen::Matrix4d X;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) X(r, c) = m[static_cast<std::size_t>(4 * r + c)];
  return X;
}

}  // namespace cfik::bench
