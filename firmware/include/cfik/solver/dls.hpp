// Damped least squares and null-space stacking for the CFIK solver. Every solve is a Cholesky
// factorisation of a small symmetric positive definite matrix (J J^T + lambda^2 I, at most 6x6);
// no SVD: with lambda^2 > 0 the system is always positive definite, so no rank decision is needed.
// Real-time safe: yes (fixed-size Eigen, no allocation).
#pragma once

#include <limits>

#include <Eigen/Core>

#include "cfik/solver/cholesky.hpp"

namespace cfik::solver_detail {

/// Damping below what S can resolve on A = J J^T does not keep A + lambda2 I positive definite
/// in rounding: a Cholesky pivot can come out <= 0 (float: lambda2 = 1e-6 against max A_ii up to
/// 4e3 with avoidance rows, where eps max A_ii is 5e-4; measured in
/// Track.ObstacleDrivingStraightAtTheArm, IiwaF). A positive lambda2 is raised to
/// 2 (R + 1) eps max_i A_ii, a bound of the order of Cholesky's backward error. In double that
/// is about 1e-11 at the largest A seen, far below the default lambda2 >= 1e-6, so double
/// results are unchanged. lambda2 = 0 (undamped) is left as it is.
template <typename S, int R>
inline S damping_floor(const Eigen::Matrix<S, R, R>& A, S lambda2) noexcept {
  if (!(lambda2 > S(0))) return lambda2;
  S max_diag = S(0);
  for (int i = 0; i < R; ++i) max_diag = A(i, i) > max_diag ? A(i, i) : max_diag;
  const S floor = S(2 * (R + 1)) * std::numeric_limits<S>::epsilon() * max_diag;
  return lambda2 > floor ? lambda2 : floor;
}

/// dq = J^T (J J^T + lambda2 I)^-1 e, lambda2 raised to damping_floor. When N is given it
/// receives the (damped) null-space projector I - J^T (J J^T + lambda2 I)^-1 J. Returns false
/// when the factorisation failed (lambda2 = 0 on a singular J, or NaN).
template <typename S, int R, int N>
inline bool dls(const Eigen::Matrix<S, R, N>& J, const Eigen::Matrix<S, R, 1>& e, S lambda2,
                Eigen::Matrix<S, N, 1>& dq, Eigen::Matrix<S, N, N>* null_projector) noexcept {
  Eigen::Matrix<S, R, R> A = J * J.transpose();
  A.diagonal().array() += damping_floor(A, lambda2);
  Eigen::Matrix<S, R, R> L;
  if (!cholesky_factor(A, L)) return false;
  Eigen::Matrix<S, R, 1> y = e;
  cholesky_solve(L, y);
  dq.noalias() = J.transpose() * y;
  if (null_projector != nullptr) {
    Eigen::Matrix<S, R, N> AiJ;
    for (int c = 0; c < N; ++c) {
      Eigen::Matrix<S, R, 1> col = J.col(c);
      cholesky_solve(L, col);
      AiJ.col(c) = col;
    }
    null_projector->setIdentity();
    null_projector->noalias() -= J.transpose() * AiJ;
  }
  return true;
}

/// Adds a scalar task a . dq = b below the tasks already in dq, inside their null space Np,
/// and removes its direction from Np (recursive task-priority stacking, damped by lambda2).
/// Returns false when the task has no room left in the null space (|Np a| ~ 0).
template <typename S, int N>
inline bool stack_scalar_task(const Eigen::Matrix<S, N, 1>& a, S b, S lambda2, Eigen::Matrix<S, N, 1>& dq,
                              Eigen::Matrix<S, N, N>& Np) noexcept {
  const Eigen::Matrix<S, N, 1> u = Np * a;
  const S au = a.dot(u);
  if (!(au > S(0))) return false;
  const S denom = au + lambda2;
  dq += u * ((b - a.dot(dq)) / denom);
  Np.noalias() -= (u / denom) * u.transpose();
  return true;
}

/// The largest factor in (0, 1] that keeps |factor dq_i| <= fraction cap_i for every i.
template <typename S, int N>
inline S step_scale(const Eigen::Matrix<S, N, 1>& dq, const Eigen::Matrix<S, N, 1>& cap, S fraction = S(1)) noexcept {
  S scale = S(1);
  for (int i = 0; i < N; ++i) {
    const S a = dq[i] < S(0) ? -dq[i] : dq[i];
    const S lim = fraction * cap[i];
    if (a * scale > lim) scale = lim / a;
  }
  return scale;
}

/// Scales dq uniformly so that |dq_i| <= cap_i for every i (keeps the direction).
template <typename S, int N>
inline void limit_step(Eigen::Matrix<S, N, 1>& dq, const Eigen::Matrix<S, N, 1>& cap) noexcept {
  const S scale = step_scale<S, N>(dq, cap);
  if (scale < S(1)) dq *= scale;
}

/// Safety first under a step cap: scales the avoidance part a to fit |a_i| <= cap_i, then adds
/// the largest fraction t in [0, 1] of the task part b that keeps |a_i + t b_i| <= cap_i.
template <typename S, int N>
inline void limit_split_step(const Eigen::Matrix<S, N, 1>& a, const Eigen::Matrix<S, N, 1>& b,
                             const Eigen::Matrix<S, N, 1>& cap, Eigen::Matrix<S, N, 1>& dq) noexcept {
  Eigen::Matrix<S, N, 1> av = a;
  limit_step(av, cap);
  S t = S(1);
  for (int i = 0; i < N; ++i) {
    if (b[i] == S(0)) continue;
    // |av_i + t b_i| <= cap_i  <=>  t <= (cap_i - sign(b_i) av_i) / |b_i|
    const S ab = b[i] < S(0) ? -b[i] : b[i];
    const S room = (b[i] > S(0) ? cap[i] - av[i] : cap[i] + av[i]) / ab;
    if (room < t) t = room > S(0) ? room : S(0);
  }
  dq = av + t * b;
}

}  // namespace cfik::solver_detail
