// Helpers shared by the model_gen kinematics tests: random joint vectors inside the limits, pose
// conversions, rotation logs, NaN-poisoning of outputs (to prove a function writes every entry),
// and central finite differences of the generated FK.
//
// Every helper is a template over a generated `Chain` (cfik::model::<name>::Chain) and, where it
// matters, a sphere set type (cfik::model::<name>::spheres_<set>::Set), so one test body runs over
// every model.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cfik::test {

/// Fixed seed of every randomized test: failures reproduce exactly.
inline constexpr std::uint64_t kSeed = 20240601;
/// Number of random configurations of the oracle tests (issue 2: 1000).
inline constexpr int kRandomConfigs = 1000;

template <typename S, int N>
using Vec = Eigen::Matrix<S, N, 1>;
using Mat4 = Eigen::Matrix4d;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

template <typename Chain, typename S = double>
using JointVec = Eigen::Matrix<S, Chain::kDof, 1>;

/// Uniform random q inside [kQMin, kQMax] of the chain.
template <typename Chain, typename S = double>
JointVec<Chain, S> random_q(std::mt19937_64& rng) {
  JointVec<Chain, S> q;
  for (int i = 0; i < Chain::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    std::uniform_real_distribution<double> u(Chain::kQMin[k], Chain::kQMax[k]);
    q[i] = static_cast<S>(u(rng));
  }
  return q;
}

/// A row-major 4x4 constant of a generated header (kX_B0, kX_NE, tools::kX_N_*) as a matrix.
inline Mat4 from_row_major(const std::array<double, 16>& a) {
  Mat4 m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      m(r, c) = a[static_cast<std::size_t>(4 * r + c)];
    }
  }
  return m;
}

inline Mat4 pose(const Mat3& R, const Vec3& p) {
  Mat4 X = Mat4::Identity();
  X.topLeftCorner<3, 3>() = R;
  X.topRightCorner<3, 1>() = p;
  return X;
}

/// log(R) as a rotation vector (axis * angle), angle in [0, pi].
inline Vec3 rotation_log(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

/// Angle (rad) of the rotation between two orientations.
inline double rotation_distance(const Mat3& A, const Mat3& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

template <typename Derived>
void poison(Eigen::MatrixBase<Derived>& m) {
  m.setConstant(std::numeric_limits<typename Derived::Scalar>::quiet_NaN());
}

/// Fills every member of a Frames<S> with NaN, so a test can check that link_frames wrote them all.
template <typename Frames>
void poison_frames(Frames& f) {
  for (auto& R : f.R_BL) poison(R);
  for (auto& p : f.p_BL) poison(p);
  for (auto& w : f.w_BJ) poison(w);
  for (auto& p : f.p_BJ) poison(p);
  poison(f.R_BE);
  poison(f.p_BE);
}

template <typename Frames>
bool frames_all_finite(const Frames& f) {
  bool ok = f.R_BE.allFinite() && f.p_BE.allFinite();
  for (const auto& R : f.R_BL) ok = ok && R.allFinite();
  for (const auto& p : f.p_BL) ok = ok && p.allFinite();
  for (const auto& w : f.w_BJ) ok = ok && w.allFinite();
  for (const auto& p : f.p_BJ) ok = ok && p.allFinite();
  return ok;
}

/// Frames of the chain at q (double).
template <typename Chain>
typename Chain::template Frames<double> frames_at(const JointVec<Chain>& q) {
  typename Chain::template Frames<double> f;
  Chain::link_frames(q, f);
  return f;
}

/// End-effector pose in B at q, from the generated FK.
template <typename Chain>
Mat4 ee_at(const JointVec<Chain>& q) {
  const auto f = frames_at<Chain>(q);
  return pose(f.R_BE, f.p_BE);
}

/// Central-difference step: the truncation error is O(h^2) ~ 1e-12 and round-off ~ eps / h ~ 1e-10.
inline constexpr double kFdStep = 1e-6;

/// 6 x n geometric Jacobian of E (linear, then angular) by central differences of the generated
/// FK; the angular part is log(R(q + h) R(q - h)^T) / (2h).
template <typename Chain>
Eigen::Matrix<double, 6, Chain::kDof> fd_jacobian(const JointVec<Chain>& q, double h = kFdStep) {
  Eigen::Matrix<double, 6, Chain::kDof> J;
  for (int j = 0; j < Chain::kDof; ++j) {
    JointVec<Chain> qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    const auto fp = frames_at<Chain>(qp);
    const auto fm = frames_at<Chain>(qm);
    J.template block<3, 1>(0, j) = (fp.p_BE - fm.p_BE) / (2 * h);
    J.template block<3, 1>(3, j) = rotation_log(fp.R_BE * fm.R_BE.transpose()) / (2 * h);
  }
  return J;
}

}  // namespace cfik::test
