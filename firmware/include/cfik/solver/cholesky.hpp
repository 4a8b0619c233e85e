// Cholesky factorisation and solve for the small fixed-size systems of the damped least squares
// step (at most 6x6). Written out rather than Eigen::LLT for three reasons:
//   - compile time: Eigen's LLT and its triangular solves were about 45% of the compile time of
//     every translation unit that instantiates a Solver (docs/solver.md, "The linear solve");
//   - one code path: the loops run over compile-time bounds only, so the work is bounded by R
//     alone (no blocked path, no workspace, nothing for the bare-metal image to link);
//   - a pivot that is NaN fails the factorisation (Eigen's test `x <= 0` lets NaN through).
// Checked against A = L L^T, A x = b and Eigen::LLT in tests/firmware/solver/cholesky_test.cpp.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace cfik::solver_detail {

/// L (lower triangle, the rest zero) with A = L L^T, from the lower triangle of the symmetric A.
/// Returns false when a pivot is not > 0 (A not positive definite, or a NaN in its lower triangle);
/// L is then unspecified. Real-time safe: yes (fixed size, no allocation, at most R square roots).
template <typename S, int R>
inline bool cholesky_factor(const Eigen::Matrix<S, R, R>& A, Eigen::Matrix<S, R, R>& L) noexcept {
  L.setZero();
  for (int j = 0; j < R; ++j) {
    S d = A(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > S(0))) return false;
    const S l_jj = std::sqrt(d);
    L(j, j) = l_jj;
    for (int i = j + 1; i < R; ++i) {
      S s = A(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / l_jj;
    }
  }
  return true;
}

/// Solves L L^T x = b in place (x holds b on entry), for L from cholesky_factor.
/// Real-time safe: yes.
template <typename S, int R>
inline void cholesky_solve(const Eigen::Matrix<S, R, R>& L, Eigen::Matrix<S, R, 1>& x) noexcept {
  for (int i = 0; i < R; ++i) {  // L y = b
    S s = x[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * x[k];
    x[i] = s / L(i, i);
  }
  for (int i = R - 1; i >= 0; --i) {  // L^T x = y
    S s = x[i];
    for (int k = i + 1; k < R; ++k) s -= L(k, i) * x[k];
    x[i] = s / L(i, i);
  }
}

}  // namespace cfik::solver_detail
