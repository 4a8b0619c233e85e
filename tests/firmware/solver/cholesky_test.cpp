// cfik::solver_detail::cholesky_factor / cholesky_solve against their definitions (L lower
// triangular with L L^T = A; A x = b) and against Eigen::LLT in double (an independent
// implementation; float cases compare with the double factor of the same matrix). Only
// double-precision Eigen::LLT is instantiated here: every Eigen decomposition costs seconds of
// compile time, on every build stage (docs/cross.md, "Time").
#include "cfik/solver/cholesky.hpp"

#include "linalg_testing.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>

namespace {

template <typename C>
class Cholesky : public ::testing::Test {
 protected:
  using Scalar = typename C::Scalar;
  using S = Scalar;
  static constexpr int R = C::kR;
  using Mat = Eigen::Matrix<S, R, R>;
  using Vec = Eigen::Matrix<S, R, 1>;
  using MatD = Eigen::Matrix<double, R, R>;
  using VecD = Eigen::Matrix<double, R, 1>;

  // Relative tolerances: a few hundred ulps of the scalar for these condition numbers (< 1e4).
  static constexpr double kTol = std::is_same_v<S, float> ? 2e-3 : 1e-10;

  Mat random_matrix() { return cfik_test::random_uniform<S, R, R>(gen); }
  /// B B^T + shift I: symmetric positive definite, smallest eigenvalue >= shift.
  Mat random_spd(S shift) {
    const Mat B = random_matrix();
    Mat A = B * B.transpose();
    A.diagonal().array() += shift;
    return A;
  }

  std::mt19937_64 gen{20261217};
};

using cfik_test::LinalgCase;
using Cases = ::testing::Types<LinalgCase<double, 3>, LinalgCase<double, 6>, LinalgCase<float, 3>, LinalgCase<float, 6>>;
TYPED_TEST_SUITE(Cholesky, Cases);

TYPED_TEST(Cholesky, ReproducesAAndMatchesEigenLlt) {
  using Sc = typename TestFixture::Scalar;
  using M = typename TestFixture::Mat;
  using MD = typename TestFixture::MatD;
  constexpr int Rows = TestFixture::R;
  for (int n = 0; n < 500; ++n) {
    const M A = this->random_spd(static_cast<Sc>(n % 2 == 0 ? 1e-2 : 1.0));
    M L;
    ASSERT_TRUE(cfik::solver_detail::cholesky_factor(A, L)) << "case " << n;
    for (int i = 0; i < Rows; ++i)
      for (int j = i + 1; j < Rows; ++j) EXPECT_EQ(L(i, j), Sc(0)) << "upper triangle, case " << n;
    const MD A_d = A.template cast<double>();
    const MD L_d = L.template cast<double>();
    const double scale = A_d.norm();
    EXPECT_LE((L_d * L_d.transpose() - A_d).norm(), this->kTol * scale) << "L L^T = A, case " << n;
    const Eigen::LLT<MD> llt(A_d);
    ASSERT_EQ(llt.info(), Eigen::Success);
    const MD L_eigen = llt.matrixL();
    EXPECT_LE((L_d - L_eigen).norm(), this->kTol * std::sqrt(scale)) << "vs Eigen::LLT, case " << n;
  }
}

TYPED_TEST(Cholesky, SolvesTheSystem) {
  using Sc = typename TestFixture::Scalar;
  for (int n = 0; n < 500; ++n) {
    const auto A = this->random_spd(static_cast<Sc>(0.1));
    const typename TestFixture::Vec b = cfik_test::random_uniform<Sc, TestFixture::R, 1>(this->gen);
    typename TestFixture::Mat L;
    ASSERT_TRUE(cfik::solver_detail::cholesky_factor(A, L));
    typename TestFixture::Vec x = b;
    cfik::solver_detail::cholesky_solve(L, x);
    // The residual, in double, of the scalar's solution (smallest eigenvalue >= 0.1, so a small
    // residual bounds the error).
    const typename TestFixture::VecD r = A.template cast<double>() * x.template cast<double>() - b.template cast<double>();
    EXPECT_LE(r.norm(), this->kTol * (1.0 + A.template cast<double>().norm() * x.template cast<double>().norm()))
        << "case " << n;
  }
}

TYPED_TEST(Cholesky, RejectsWhatIsNotPositiveDefinite) {
  using Sc = typename TestFixture::Scalar;
  using M = typename TestFixture::Mat;
  using MD = typename TestFixture::MatD;
  constexpr int Rows = TestFixture::R;
  M L;
  EXPECT_FALSE(cfik::solver_detail::cholesky_factor(M::Zero().eval(), L)) << "zero";
  EXPECT_FALSE(cfik::solver_detail::cholesky_factor((-M::Identity()).eval(), L)) << "negative definite";
  // Indefinite: B diag(1, ..., 1, -1, 1, ...) B^T with a random invertible B has one negative
  // eigenvalue (Sylvester's law of inertia). Eigen's LLT agrees.
  for (int n = 0; n < 100; ++n) {
    // Invertible in practice; were B singular, A would still not be positive definite.
    const M B = this->random_matrix() + M::Identity() * Sc(2);
    Eigen::Matrix<Sc, Rows, 1> d = Eigen::Matrix<Sc, Rows, 1>::Ones();
    d[n % Rows] = Sc(-1);
    const M A = B * d.asDiagonal() * B.transpose();
    EXPECT_FALSE(cfik::solver_detail::cholesky_factor(A, L)) << "indefinite, case " << n;
    EXPECT_NE(Eigen::LLT<MD>(A.template cast<double>()).info(), Eigen::Success) << "Eigen disagrees, case " << n;
  }
  // A NaN anywhere in the lower triangle reaches a pivot and fails it (Eigen's LLT reports
  // success for a NaN diagonal).
  const Sc nan = std::numeric_limits<Sc>::quiet_NaN();
  for (int i = 0; i < Rows; ++i) {
    for (int j = 0; j <= i; ++j) {
      M A = this->random_spd(Sc(1));
      A(i, j) = nan;
      A(j, i) = nan;
      EXPECT_FALSE(cfik::solver_detail::cholesky_factor(A, L)) << "NaN at (" << i << ", " << j << ")";
    }
  }
}

}  // namespace
