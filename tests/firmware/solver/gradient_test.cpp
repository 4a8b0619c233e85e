// grad psi(q) = sum_m J_m(q)^T d psi / d p_m (constraints.hpp) against central finite
// differences of the summed psi(q) = sum over pairs of max(psi, 0), for sphere obstacles (moving
// and static velocity models) and static boxes and cylinders, on baxter_right and iiwa7.
#include <gtest/gtest.h>

#include "cfik/scene.hpp"
#include "cfik/solver/constraints.hpp"
#include "solver_testing.hpp"

namespace {

using namespace cfik_test;

template <class Arm>
class Gradient : public ::testing::Test {};
using DoubleArms = ::testing::Types<BaxterD, IiwaD>;
TYPED_TEST_SUITE(Gradient, DoubleArms);

// Obstacles near random robot spheres, so that most cases have a few pairs with psi > 0.
template <class Arm, class Q>
cfik::Scene<double> scene_near(const Q& q, cfik::Rng& rng, bool spheres, bool shapes) {
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  typename Chain::template Frames<double> f;
  Chain::link_frames(q, f);
  Eigen::Matrix<double, 3, Spheres::kSpheres> c;
  Spheres::centres(f, c);
  cfik::Scene<double> scene;
  for (int k = 0; k < 3; ++k) {
    const int m = static_cast<int>(rng.uniform(0, Spheres::kSpheres - 1e-9));
    const Eigen::Vector3d dir = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const double r_m = Spheres::kRadius[static_cast<std::size_t>(m)];
    if (spheres) {
      cfik::SphereObstacle<double> o;
      o.radius_m = rng.uniform(0.05, 0.15);
      o.p_B = c.col(m) + dir * (r_m + o.radius_m + rng.uniform(0.02, 0.4));
      o.v_B = -dir * rng.uniform(0.0, 0.6) + Eigen::Vector3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0);
      EXPECT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
    }
    if (shapes) {
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(rng.uniform(-3, 3), Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 1).normalized())
              .toRotationMatrix();
      cfik::BoxObstacle<double> b;
      b.X_BO.R = R;
      b.half_extents_m = Eigen::Vector3d(rng.uniform(0.05, 0.2), rng.uniform(0.05, 0.2), rng.uniform(0.05, 0.2));
      b.X_BO.p = c.col(m) + dir * (r_m + b.half_extents_m.maxCoeff() + rng.uniform(0.0, 0.2));
      EXPECT_EQ(scene.add_box(b), cfik::AddResult::ok);
      cfik::CylinderObstacle<double> cy;
      cy.X_BO.R = R.transpose();
      cy.radius_m = rng.uniform(0.03, 0.1);
      cy.half_length_m = rng.uniform(0.05, 0.3);
      cy.X_BO.p = c.col(m) - dir * (r_m + cy.radius_m + rng.uniform(0.0, 0.2));
      EXPECT_EQ(scene.add_cylinder(cy), cfik::AddResult::ok);
    }
  }
  return scene;
}

template <class Arm>
void check_gradients(bool spheres, bool shapes, double dt, int seed) {
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  using Q = Eigen::Matrix<double, Chain::kDof, 1>;
  cfik::Rng rng(static_cast<std::uint64_t>(seed));
  cfik::ConstraintConfig<double> cfg;
  cfg.dt_s = dt;
  int checked = 0;
  for (int t = 0; t < 400 && checked < 150; ++t) {
    const Q q0 = random_q<Arm>(rng, 0.05);
    Q q = q0;
    if (dt > 0) {
      for (int i = 0; i < Chain::kDof; ++i) q[i] += rng.uniform(-0.02, 0.02);
    }
    const auto scene = scene_near<Arm>(q, rng, spheres, shapes);
    Q grad;
    const auto ev = cfik::constraint_gradient<Chain, Spheres>(q, q0, scene, cfg, grad);
    if (ev.active == 0) continue;
    // Away from the kinks of max(psi, 0) and of the active set: every pair |psi| > 1e-4, and
    // the value is not changing pair membership within the difference step.
    const double h = 1e-6;
    Q fd;
    bool smooth = true;
    for (int j = 0; j < Chain::kDof && smooth; ++j) {
      Q qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      Q g_unused;
      const auto ep = cfik::constraint_gradient<Chain, Spheres>(qp, q0, scene, cfg, g_unused);
      const auto em = cfik::constraint_gradient<Chain, Spheres>(qm, q0, scene, cfg, g_unused);
      smooth = ep.active == ev.active && em.active == ev.active && ep.overlap == ev.overlap && em.overlap == ev.overlap;
      fd[j] = (ep.psi_sum - em.psi_sum) / (2 * h);
    }
    if (!smooth) continue;
    const double scale = std::max(1.0, grad.cwiseAbs().maxCoeff());
    EXPECT_LE((grad - fd).cwiseAbs().maxCoeff(), 2e-4 * scale)
        << "case " << t << "\n grad " << grad.transpose() << "\n fd   " << fd.transpose();
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

TYPED_TEST(Gradient, MovingSpheresWithVelocityFromQ0) { check_gradients<TypeParam>(true, false, 0.01, 1); }
TYPED_TEST(Gradient, StaticCheckOfSpheres) { check_gradients<TypeParam>(true, false, 0.0, 2); }
TYPED_TEST(Gradient, BoxesAndCylindersWithVelocity) { check_gradients<TypeParam>(false, true, 0.05, 3); }
TYPED_TEST(Gradient, BoxesAndCylindersStatic) { check_gradients<TypeParam>(false, true, 0.0, 4); }
TYPED_TEST(Gradient, EverythingTogether) { check_gradients<TypeParam>(true, true, 0.02, 5); }

TEST(GradientFloat, AgreesWithDouble) {
  using Arm = BaxterD;
  using Chain = Arm::Chain;
  using Spheres = Arm::Spheres;
  cfik::Rng rng(11);
  cfik::ConstraintConfig<double> cfg;
  cfg.dt_s = 0.01;
  cfik::ConstraintConfig<float> cfg_f;
  cfg_f.dt_s = 0.01f;
  int checked = 0;
  for (int t = 0; t < 200; ++t) {
    const Eigen::Matrix<double, 7, 1> q0 = random_q<Arm>(rng, 0.05);
    Eigen::Matrix<double, 7, 1> q = q0;
    for (int i = 0; i < 7; ++i) q[i] += rng.uniform(-0.02, 0.02);
    const auto scene = scene_near<Arm>(q, rng, true, false);
    cfik::Scene<float> scene_f;
    for (int i = 0; i < scene.sphere_count(); ++i) {
      const auto& o = scene.sphere(i);
      cfik::SphereObstacle<float> of;
      of.p_B = o.p_B.cast<float>();
      of.v_B = o.v_B.cast<float>();
      of.radius_m = static_cast<float>(o.radius_m);
      ASSERT_EQ(scene_f.add_sphere(of), cfik::AddResult::ok);
    }
    Eigen::Matrix<double, 7, 1> g;
    Eigen::Matrix<float, 7, 1> gf;
    const auto ev = cfik::constraint_gradient<Chain, Spheres>(q, q0, scene, cfg, g);
    const Eigen::Matrix<float, 7, 1> qf = q.cast<float>(), q0f = q0.cast<float>();
    const auto evf = cfik::constraint_gradient<Chain, Spheres>(qf, q0f, scene_f, cfg_f, gf);
    if (ev.active == 0 || ev.active != evf.active) continue;
    // The velocities are differences of nearby positions over dt: float loses ~1e-7 m / 0.01 s.
    EXPECT_NEAR(static_cast<double>(evf.psi_sum), ev.psi_sum, 1e-3 * std::max(1.0, ev.psi_sum));
    EXPECT_LE((gf.cast<double>() - g).cwiseAbs().maxCoeff(), 2e-2 * std::max(1.0, g.cwiseAbs().maxCoeff()));
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

}  // namespace
