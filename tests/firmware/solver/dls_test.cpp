// cfik::solver_detail::dls against the equations that define it, checked by their residuals (no
// second solver, so nothing here shares dls's arithmetic; and no Eigen decomposition to compile):
// J^T (J J^T + l2 I)^-1 e = dq  <=>  (J^T J + l2 I) dq = J^T e, and the damped null-space
// projector P = I - J^T (J J^T + l2 I)^-1 J  <=>  (J^T J + l2 I) P = l2 I.
#include "cfik/solver/dls.hpp"

#include "linalg_testing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>

namespace {

template <typename C>
class Dls : public ::testing::Test {
 protected:
  using Scalar = typename C::Scalar;
  using S = Scalar;
  static constexpr int R = C::kR;
  static constexpr int N = 7;
  using Jac = Eigen::Matrix<S, R, N>;
  using Err = Eigen::Matrix<S, R, 1>;
  using Step = Eigen::Matrix<S, N, 1>;
  using Proj = Eigen::Matrix<S, N, N>;
  static constexpr double kTol = std::is_same_v<S, float> ? 1e-3 : 1e-10;

  Jac random_jacobian() { return cfik_test::random_uniform<S, R, N>(gen); }
  Err random_error() { return cfik_test::random_uniform<S, R, 1>(gen); }

  /// Residuals, in double, of the defining equations, relative to the size of their terms.
  static void residuals(const Jac& J_s, const Err& e_s, double l2, const Step& dq_s, const Proj& P_s,
                        double& step_residual, double& projector_residual) {
    const Eigen::Matrix<double, R, N> J = J_s.template cast<double>();
    Eigen::Matrix<double, N, N> M = J.transpose() * J;
    M.diagonal().array() += l2;
    const Eigen::Matrix<double, N, 1> rhs = J.transpose() * e_s.template cast<double>();
    const Eigen::Matrix<double, N, 1> dq = dq_s.template cast<double>();
    step_residual = (M * dq - rhs).norm() / (rhs.norm() + M.norm() * dq.norm());
    const Eigen::Matrix<double, N, N> P = P_s.template cast<double>();
    projector_residual = (M * P - l2 * Eigen::Matrix<double, N, N>::Identity()).norm() / (l2 + M.norm() * P.norm());
  }

  std::mt19937_64 gen{20261218};
};

using cfik_test::LinalgCase;
using Cases = ::testing::Types<LinalgCase<double, 6>, LinalgCase<double, 3>, LinalgCase<float, 6>, LinalgCase<float, 3>>;
TYPED_TEST_SUITE(Dls, Cases);

TYPED_TEST(Dls, SatisfiesTheNormalEquations) {
  using Sc = typename TestFixture::Scalar;
  for (int n = 0; n < 300; ++n) {
    auto J = this->random_jacobian();
    if (n % 3 == 0) J.row(1) = J.row(0);  // rank deficient: the damping alone keeps it solvable
    const auto e = this->random_error();
    const double l2 = n % 2 == 0 ? 1e-2 : 0.25;
    typename TestFixture::Step dq;
    typename TestFixture::Proj P;
    ASSERT_TRUE(cfik::solver_detail::dls(J, e, static_cast<Sc>(l2), dq, &P)) << "case " << n;
    double step_residual = 0.0, projector_residual = 0.0;
    TestFixture::residuals(J, e, l2, dq, P, step_residual, projector_residual);
    EXPECT_LE(step_residual, this->kTol) << "case " << n;
    EXPECT_LE(projector_residual, this->kTol) << "case " << n;
    // Without a projector the step is the same, bit for bit.
    typename TestFixture::Step dq_only;
    ASSERT_TRUE(cfik::solver_detail::dls(J, e, static_cast<Sc>(l2), dq_only, static_cast<typename TestFixture::Proj*>(nullptr)));
    EXPECT_EQ(dq_only, dq) << "case " << n;
  }
}

TYPED_TEST(Dls, FailsWithoutDampingOnASingularJacobianAndOnNaN) {
  using Sc = typename TestFixture::Scalar;
  typename TestFixture::Step dq;
  typename TestFixture::Proj P;
  auto J = this->random_jacobian();
  J.row(TestFixture::R - 1).setZero();  // J J^T has an exactly zero pivot
  EXPECT_FALSE(cfik::solver_detail::dls(J, this->random_error(), Sc(0), dq, &P));
  // The same Jacobian with damping is fine.
  EXPECT_TRUE(cfik::solver_detail::dls(J, this->random_error(), Sc(1e-2), dq, &P));
  auto J_nan = this->random_jacobian();
  J_nan(0, 3) = std::numeric_limits<Sc>::quiet_NaN();
  EXPECT_FALSE(cfik::solver_detail::dls(J_nan, this->random_error(), Sc(1e-2), dq, &P));
}

// A rank-deficient J J^T with entries of order 1e3 (avoidance rows are that large) and the
// default damping 1e-6: in float, eps max A_ii is 5e-4, so the damping alone does not keep the
// pivots positive in rounding, and the factorisation used to fail (track then held the arm, see
// dls.hpp). The step must exist and solve the normal equations with the damping raised to the
// floor 2 (R + 1) eps max_i A_ii (recomputed here in double from J), to the accuracy the
// system's condition number kappa = (max_i A_ii + l2) / l2 allows: 10 kappa eps (the worst of
// the 100 cases uses 0.015 to 0.17 of it, by scalar and R). The projector is far better
// conditioned.
TYPED_TEST(Dls, DampingBelowTheScalarsResolutionIsRaised) {
  using Sc = typename TestFixture::Scalar;
  constexpr int kR = TestFixture::R;
  constexpr double eps = std::numeric_limits<Sc>::epsilon();
  constexpr double kProjectorTol = std::is_same_v<Sc, float> ? 1e-5 : TestFixture::kTol;
  for (int n = 0; n < 100; ++n) {
    auto J = this->random_jacobian();
    J.row(kR - 1) = J.row(kR - 2);  // exactly singular J J^T
    J *= Sc(40);
    const auto e = this->random_error();
    typename TestFixture::Step dq;
    typename TestFixture::Proj P;
    ASSERT_TRUE(cfik::solver_detail::dls(J, e, Sc(1e-6), dq, &P)) << "case " << n;
    ASSERT_TRUE(dq.allFinite() && P.allFinite()) << "case " << n;
    const Eigen::Matrix<double, kR, TestFixture::N> Jd = J.template cast<double>();
    const double max_diag = (Jd * Jd.transpose()).diagonal().maxCoeff();
    const double l2 = std::max(1e-6, 2.0 * (kR + 1) * eps * max_diag);
    double step_residual = 0.0, projector_residual = 0.0;
    TestFixture::residuals(J, e, l2, dq, P, step_residual, projector_residual);
    EXPECT_LE(step_residual, 10.0 * (max_diag + l2) / l2 * eps) << "case " << n;
    EXPECT_LE(projector_residual, kProjectorTol) << "case " << n;
  }
}

}  // namespace
