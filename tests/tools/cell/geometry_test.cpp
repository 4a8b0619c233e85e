// The report's clearance geometry against brute force: sampled points of the solid shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cfik_cell/geometry.hpp"

namespace {

double brute_box(const Eigen::Vector3d& p, const Eigen::Isometry3d& X, const Eigen::Vector3d& h) {
  // Outside: distance to the nearest point of the box by clamping in O (independent formula:
  // a dense grid search over the box surface).
  const Eigen::Vector3d q = X.inverse() * p;
  const bool inside = (q.cwiseAbs() - h).maxCoeff() < 0;
  double best = 1e9;
  const int n = 40;
  for (int f = 0; f < 3; ++f) {
    for (int s = -1; s <= 1; s += 2) {
      for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
          Eigen::Vector3d x;
          x[f] = s * h[f];
          x[(f + 1) % 3] = h[(f + 1) % 3] * (2.0 * i / n - 1.0);
          x[(f + 2) % 3] = h[(f + 2) % 3] * (2.0 * j / n - 1.0);
          best = std::min(best, (x - q).norm());
        }
      }
    }
  }
  return inside ? -best : best;
}

}  // namespace

TEST(CellGeometry, BoxSignedDistanceMatchesSurfaceSearch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.2, -0.1, 0.3);
  const Eigen::Vector3d h(0.3, 0.2, 0.1);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double d = cfik::cell::point_box_signed_distance(p, X, h);
    EXPECT_NEAR(d, brute_box(p, X, h), 0.012) << p.transpose();
  }
}

TEST(CellGeometry, CylinderSignedDistanceKnownPoints) {
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0.5, 0, 0}, X, 0.2, 0.5), 0.3, 1e-12);
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0, 0, 0.8}, X, 0.2, 0.5), 0.3, 1e-12);
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0.6, 0, 0.9}, X, 0.2, 0.5), std::sqrt(0.4 * 0.4 + 0.4 * 0.4), 1e-12);  // past the rim
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0, 0, 0}, X, 0.2, 0.5), -0.2, 1e-12);
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0.1, 0, 0.45}, X, 0.2, 0.5), -0.05, 1e-12);
}
