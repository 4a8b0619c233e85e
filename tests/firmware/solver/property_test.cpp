// Property tests over random scenes (moving spheres, static boxes and cylinders near the arm):
// outputs always inside the position limits; track never exceeds the velocity limits over dt;
// hold returns q_now; and when track reports a collision-free step (converged / off_target), a
// brute-force check of the exact geometry over the step (each robot sphere moving on the segment
// from its position at q_now to that at q_cmd, the obstacles keeping their velocity) finds no
// overlap, and none at the end of the step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cfik/scene.hpp"
#include "solver_testing.hpp"

namespace {

using namespace cfik_test;

template <class Arm>
class Property : public ::testing::Test {};
using Arms = ::testing::Types<BaxterD, BaxterF, IiwaD, IiwaF>;
TYPED_TEST_SUITE(Property, Arms);

double box_signed_distance(const Eigen::Vector3d& p_B, const Eigen::Matrix3d& R_BO, const Eigen::Vector3d& p_BO,
                           const Eigen::Vector3d& h) {
  const Eigen::Vector3d d = (R_BO.transpose() * (p_B - p_BO)).cwiseAbs() - h;
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

double cylinder_signed_distance(const Eigen::Vector3d& p_B, const Eigen::Matrix3d& R_BO, const Eigen::Vector3d& p_BO,
                                double radius, double half_length) {
  const Eigen::Vector3d x = R_BO.transpose() * (p_B - p_BO);
  const Eigen::Vector2d d(std::hypot(x.x(), x.y()) - radius, std::abs(x.z()) - half_length);
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

TYPED_TEST(Property, RandomScenes) {
  using Arm = TypeParam;
  using S = typename Arm::S;
  using Chain = typename Arm::Chain;
  using Spheres = typename Arm::Spheres;
  using Sv = cfik::Solver<Chain, Spheres, S>;
  using Q = typename Sv::JointVector;
  constexpr int M = Spheres::kSpheres;
  Sv solver;
  cfik::Rng rng(77);
  int counts[6] = {};
  int evading_checked = 0;
  int evading_pairs_checked = 0;  // evading pairs whose step touched (step_min <= 0): the check ran
  for (int t = 0; t < kPropertyScenes; ++t) {
    const Q q_now = random_q<Arm>(rng, 0.02);
    const Q q_goal = random_q<Arm>(rng, 0.02);
    auto target = target_of<Arm>(rng.uniform() < 0.5 ? q_goal : q_now);
    if (rng.uniform() < 0.3) target.mode = cfik::TaskMode::position;
    const double dts[3] = {0.002, 0.01, 0.05};
    const S dt = static_cast<S>(dts[static_cast<int>(rng.uniform(0, 3 - 1e-9))]);
    const auto c0 = centres_of<Arm>(q_now);
    cfik::Scene<S> scene;
    const int n_spheres = static_cast<int>(rng.uniform(0, 7));
    for (int k = 0; k < n_spheres; ++k) {
      const int m = static_cast<int>(rng.uniform(0, M - 1e-9));
      const Eigen::Vector3d dir = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
      cfik::SphereObstacle<S> o;
      const double r = rng.uniform(0.03, 0.2);
      o.radius_m = static_cast<S>(r);
      o.p_B = (c0.col(m) + dir * (Spheres::kRadius[std::size_t(m)] + r + rng.uniform(-0.05, 0.5))).template cast<S>();
      o.v_B = (-dir * rng.uniform(0.0, 1.0) + Eigen::Vector3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)))
                  .template cast<S>();
      ASSERT_EQ(scene.add_sphere(o), cfik::AddResult::ok);
    }
    if (rng.uniform() < 0.5) {
      const int m = static_cast<int>(rng.uniform(0, M - 1e-9));
      cfik::BoxObstacle<S> b;
      b.X_BO.R = Eigen::AngleAxisd(rng.uniform(-3, 3), Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 1).normalized())
                     .toRotationMatrix()
                     .template cast<S>();
      b.half_extents_m = Eigen::Vector3d(rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3)).template cast<S>();
      const Eigen::Vector3d dir = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
      b.X_BO.p = (c0.col(m) + dir * (Spheres::kRadius[std::size_t(m)] + rng.uniform(0.0, 0.5) +
                                      static_cast<double>(b.half_extents_m.maxCoeff())))
                     .template cast<S>();
      ASSERT_EQ(scene.add_box(b), cfik::AddResult::ok);
    }
    if (rng.uniform() < 0.3) {
      const int m = static_cast<int>(rng.uniform(0, M - 1e-9));
      cfik::CylinderObstacle<S> cy;
      cy.X_BO.R = Eigen::AngleAxisd(rng.uniform(-3, 3), Eigen::Vector3d(1, rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized())
                      .toRotationMatrix()
                      .template cast<S>();
      cy.radius_m = static_cast<S>(rng.uniform(0.02, 0.15));
      cy.half_length_m = static_cast<S>(rng.uniform(0.05, 0.4));
      const Eigen::Vector3d dir = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
      cy.X_BO.p = (c0.col(m) + dir * (Spheres::kRadius[std::size_t(m)] + static_cast<double>(cy.radius_m) +
                                       rng.uniform(0.0, 0.4)))
                      .template cast<S>();
      ASSERT_EQ(scene.add_cylinder(cy), cfik::AddResult::ok);
    }

    // solve: always inside the limits.
    Q q_solved;
    const auto rs = solver.solve(target, q_now, scene, q_solved);
    ASSERT_NE(rs.status, cfik::Status::invalid_input);
    ASSERT_TRUE(inside_limits(q_solved, Chain::kQMin, Chain::kQMax)) << "scene " << t;

    Q q_cmd;
    const auto r = solver.track(target, q_now, scene, dt, q_cmd);
    ASSERT_NE(r.status, cfik::Status::invalid_input);
    counts[static_cast<int>(r.status)]++;
    ASSERT_TRUE(inside_limits(q_cmd, Chain::kQMin, Chain::kQMax)) << "scene " << t;
    for (int i = 0; i < Chain::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      ASSERT_LE(std::abs(static_cast<double>(q_cmd[i]) - static_cast<double>(q_now[i])),
                Chain::kVMax[k] * static_cast<double>(dt) + 1e-12)
          << "scene " << t << " joint " << i;
    }
    if (r.status == cfik::Status::hold) {
      EXPECT_EQ(q_cmd, q_now);
    }
    if (r.status == cfik::Status::evading) {
      // An evading step may still touch a sphere obstacle, but never worse than holding: per
      // pair, when the step's smallest gap over [0, dt] (or its final gap) is negative it is not
      // below holding's. Brute force over N samples of the solver's motion model; the gap is
      // 1-Lipschitz in the relative path length, so a sampled minimum is at most
      // |relative displacement| / (2 N) above the true one.
      ++evading_checked;
      const auto cs = independent_centres<Arm>(q_now);
      const auto ce = independent_centres<Arm>(q_cmd);
      const int N = 400;
      const double dtd = static_cast<double>(dt);
      // The solver compares gaps in S with a tolerance of 64 epsilon (7.6e-6 m in float) on top
      // of float FK rounding (about 1e-6 m): "no worse" holds to that resolution.
      const double fp = (sizeof(S) == 8 ? 1e-9 : 1e-5) + 2 * kFkAgree_m;  // the centres: independent FK
      for (int m = 0; m < M; ++m) {
        const double r_m = Spheres::kRadius[std::size_t(m)];
        for (int i = 0; i < scene.sphere_count(); ++i) {
          const auto& o = scene.sphere(i);
          const double R = r_m + static_cast<double>(o.radius_m) + static_cast<double>(solver.params().margin_m);
          const Eigen::Vector3d o_p = o.p_B.template cast<double>(), o_v = o.v_B.template cast<double>();
          double step_min = 1e9, hold_min = 1e9;
          for (int j = 0; j <= N; ++j) {
            const double s = static_cast<double>(j) / N;
            const Eigen::Vector3d p_A = o_p + s * dtd * o_v;
            step_min = std::min(step_min, (cs.col(m) + s * (ce.col(m) - cs.col(m)) - p_A).norm() - R);
            hold_min = std::min(hold_min, (cs.col(m) - p_A).norm() - R);
          }
          const double step_end = (ce.col(m) - (o_p + dtd * o_v)).norm() - R;
          const double hold_end = (cs.col(m) - (o_p + dtd * o_v)).norm() - R;
          const double slack = ((ce.col(m) - cs.col(m)) - dtd * o_v).norm() / (2.0 * N) + fp;
          if (step_min <= 0) {
            ++evading_pairs_checked;
            EXPECT_GE(step_min, hold_min - slack) << "scene " << t << " sphere " << m << " obstacle " << i;
          }
          if (step_end <= 0) {
            EXPECT_GE(step_end, hold_end - fp) << "scene " << t << " sphere " << m << " obstacle " << i;
          }
        }
      }
    }
    if (r.status != cfik::Status::converged && r.status != cfik::Status::off_target) continue;
    // Brute force over the step, in the solver's motion model: every sphere centre moves on the
    // straight segment from its position at q_now to its position at q_cmd (the end is exactly the
    // commanded configuration), every obstacle sphere keeps its velocity. Pairs already in contact
    // at the start are judged at the end of the step only. (A joint-space interpolation leaves
    // that segment by about L dq^2 / 8 mid-step; docs/solver.md: cover it with margin_m.) The
    // minimum over the whole segment s in [0, 1], not samples: for a sphere obstacle the
    // centre distance ||a + s b|| in closed form; for a box or cylinder by golden-section search,
    // exact up to |segment| 0.618^kGolden (1-Lipschitz distance), since the signed distance to
    // a convex shape is convex along a line.
    const double dtd = static_cast<double>(dt);
    const double tol = (sizeof(S) == 8 ? 1e-9 : 2e-6) + kFkAgree_m;  // the centres: independent FK
    constexpr int kGolden = 60;
    const auto cs = independent_centres<Arm>(q_now);
    const auto ce = independent_centres<Arm>(q_cmd);
    auto segment_min = [&](auto&& f) {  // min of a convex f on [0, 1]
      const double g = 0.5 * (std::sqrt(5.0) - 1.0);
      double lo = 0.0, hi = 1.0, x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
      for (int it = 0; it < kGolden; ++it) {
        if (f1 <= f2) {
          hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
        } else {
          lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
        }
      }
      return std::min({f(0.0), f(1.0), f1, f2});
    };
    for (int m = 0; m < M; ++m) {
      const double r_m = Spheres::kRadius[std::size_t(m)];
      const Eigen::Vector3d seg = ce.col(m) - cs.col(m);
      const double golden_slack = seg.norm() * std::pow(0.5 * (std::sqrt(5.0) - 1.0), kGolden);
      for (int i = 0; i < scene.sphere_count(); ++i) {
        const auto& o = scene.sphere(i);
        const double R = r_m + static_cast<double>(o.radius_m);
        const Eigen::Vector3d a = cs.col(m) - o.p_B.template cast<double>();
        const Eigen::Vector3d bv = seg - dtd * o.v_B.template cast<double>();
        double d_min = (a + bv).norm();  // the end of the step
        if (a.norm() > R) {
          const double bb = bv.squaredNorm();
          const double s = bb > 0.0 ? std::clamp(-a.dot(bv) / bb, 0.0, 1.0) : 0.0;
          d_min = std::min(d_min, (a + s * bv).norm());
        }
        ASSERT_GE(d_min, R - tol) << "scene " << t << " sphere " << m << " obstacle " << i << " " << cfik::to_string(r.status);
      }
      for (int i = 0; i < scene.box_count(); ++i) {
        const auto& b = scene.box(i);
        auto sd = [&](double s) {
          return box_signed_distance(cs.col(m) + s * seg, b.X_BO.R.template cast<double>(), b.X_BO.p.template cast<double>(),
                                     b.half_extents_m.template cast<double>());
        };
        const double sd_min = sd(0.0) <= r_m ? sd(1.0) : segment_min(sd);
        ASSERT_GE(sd_min, r_m - tol - golden_slack) << "scene " << t << " sphere " << m << " box";
      }
      for (int i = 0; i < scene.cylinder_count(); ++i) {
        const auto& cy = scene.cylinder(i);
        auto sd = [&](double s) {
          return cylinder_signed_distance(cs.col(m) + s * seg, cy.X_BO.R.template cast<double>(),
                                          cy.X_BO.p.template cast<double>(), static_cast<double>(cy.radius_m),
                                          static_cast<double>(cy.half_length_m));
        };
        const double sd_min = sd(0.0) <= r_m ? sd(1.0) : segment_min(sd);
        ASSERT_GE(sd_min, r_m - tol - golden_slack) << "scene " << t << " sphere " << m << " cylinder";
      }
    }
  }
  // The scenes exercise every outcome of track.
  EXPECT_GT(counts[static_cast<int>(cfik::Status::off_target)], 0);
  EXPECT_GT(counts[static_cast<int>(cfik::Status::evading)] + counts[static_cast<int>(cfik::Status::hold)], 0);
  this->RecordProperty("evading_checked", evading_checked);
  this->RecordProperty("evading_pairs_checked", evading_pairs_checked);
  std::printf("[ info     ] evading steps %d, touching pairs checked against holding %d\n", evading_checked,
              evading_pairs_checked);
  EXPECT_GT(evading_pairs_checked, 0) << "no evading step touched: the no-worse-than-holding check never ran";
}

}  // namespace
