// grad psi(q) = sum_m J_m(q)^T d psi / d p_m (constraints.hpp) against finite differences of the
// summed psi(q) = sum over pairs of max(psi, 0), for sphere obstacles (moving and static velocity
// models) and static boxes and cylinders, on baxter_right and iiwa7. psi is piecewise smooth:
// points where the differences do not measure the derivative are skipped (check_gradients).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
    const double tol = 2e-4 * std::max(1.0, grad.cwiseAbs().maxCoeff());
    // Differences along each joint j on the stencil -h, -h/2, 0, h/2, h (f(0) = ev.psi_sum):
    //   fw = (4 f(h/2) - 3 f(0) - f(h)) / h,  bw = (3 f(0) - 4 f(-h/2) + f(-h)) / h
    // (second-order one-sided), compared with fd = (fw + bw) / 2 = 2 c(h/2) - c(h), where
    // c(s) = (f(s) - f(-s)) / (2 s). The case is skipped, as a point where differences with
    // step h do not measure the derivative, when for some j:
    //  - the count of pairs with psi > 0 or the overlap flag differs at +-h (a pair's psi crossing
    //    0: the kink of max(psi, 0); a sphere pair's overlap onset, where psi jumps);
    //  - |fw - bw| > tol / 2: a kink (slope jump) within +-h, or a curvature jump too large for
    //    the step (e.g. t* reaching tau, where psi is only C^1). A kink on one side leaves the
    //    other side's difference exact and moves fd by exactly half of fw - bw, so a kink that
    //    passes costs at most tol / 4. Curvature does not trip it (fw - bw = O(h^3) for a smooth
    //    psi sum), unlike first-order one-sided differences (h f''). Kinks met over many seeds,
    //    all of static shapes (docs/collision.md, "Gradients"): the centre path grazing an edge
    //    or the rim (min sd crossing 0 there), the minimiser jumping (motion nearly parallel to a
    //    face), the end point x(tau) on an inside ridge, the path crossing a cylinder's axis;
    //  - |c(h) - c(h/2)| > tol / 2: not converged (h^2 f''' / 8, and fd's truncation error is 2/3
    //    of that), e.g. a sphere pair a few um from contact, where d psi / d c ~ 1 / cos(alpha)
    //    changes on the scale of h.
    // Otherwise |grad - fd| <= tol: a correct gradient passes with margin. The skips depend on
    // psi values and on tol's scale max(1, |grad|), so a wrong gradient's size changes how strict
    // they are; mutants with one term scaled by 1.01 or 1.001 still fail (measured 2026-12-17).
    const double h = 1e-6;
    Q fd;
    bool smooth = true;
    for (int j = 0; j < Chain::kDof && smooth; ++j) {
      const double step[4] = {-h, -h / 2, h / 2, h};
      double f[4];
      for (int k = 0; k < 4; ++k) {
        Q qs = q;
        qs[j] += step[k];
        Q g_unused;
        const auto es = cfik::constraint_gradient<Chain, Spheres>(qs, q0, scene, cfg, g_unused);
        f[k] = es.psi_sum;
        const bool end = k == 0 || k == 3;
        if (end && (es.active != ev.active || es.overlap != ev.overlap)) smooth = false;
      }
      const double fw = (4 * f[2] - 3 * ev.psi_sum - f[3]) / h;
      const double bw = (3 * ev.psi_sum - 4 * f[1] + f[0]) / h;
      const double c_h = (f[3] - f[0]) / (2 * h);
      const double c_h2 = (f[2] - f[1]) / h;
      smooth = smooth && std::abs(fw - bw) <= tol / 2 && std::abs(c_h - c_h2) <= tol / 2;
      fd[j] = (fw + bw) / 2;
    }
    if (!smooth) continue;
    EXPECT_LE((grad - fd).cwiseAbs().maxCoeff(), tol)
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
