// The report's clearance geometry against exact references (clamped nearest point outside, the
// smallest face depth inside) and known points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "cfik_cell/geometry.hpp"

namespace {

// Exact references, in the shape's own frame O (the test makes its points there and maps them to
// the world with X, so the references need no inverse transform). Outside: the distance to the
// nearest point of the solid, found by clamping; inside (or on the surface): minus the smallest
// distance to a face.
double ref_box(const Eigen::Vector3d& q, const Eigen::Vector3d& h) {
  Eigen::Vector3d nearest;
  for (int i = 0; i < 3; ++i) nearest[i] = std::clamp(q[i], -h[i], h[i]);
  const double outside = (q - nearest).norm();
  if (outside > 0.0) return outside;
  double depth = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) depth = std::min(depth, h[i] - std::abs(q[i]));
  return -depth;
}

double ref_cylinder(const Eigen::Vector3d& q, double radius, double half_length) {
  const double r = std::sqrt(q.x() * q.x() + q.y() * q.y());
  Eigen::Vector3d nearest = q;
  if (r > radius) nearest.head<2>() *= radius / r;  // onto the side, same azimuth
  nearest.z() = std::clamp(q.z(), -half_length, half_length);
  const double outside = (q - nearest).norm();
  if (outside > 0.0) return outside;
  return -std::min(radius - r, half_length - std::abs(q.z()));
}

Eigen::Isometry3d rotated_shifted_pose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.2, -0.1, 0.3);
  return X;
}

constexpr double kTol = 1e-12;

// One point: the distance equals the reference, with the reference's sign; counts the points of
// each branch (inside, outside; the surface itself, within 1e-9, counts as neither).
struct BranchCount {
  int inside = 0, outside = 0;
  void check(double want, double got, const char* what, const Eigen::Vector3d& q_O) {
    EXPECT_NEAR(got, want, kTol) << what << " q_O = " << q_O.transpose();
    if (want < -1e-9) {
      ++inside;
      EXPECT_LT(got, 0.0) << what << " q_O = " << q_O.transpose();
    } else if (want > 1e-9) {
      ++outside;
      EXPECT_GT(got, 0.0) << what << " q_O = " << q_O.transpose();
    }
  }
};

}  // namespace

// Half the points inside the box, the rest on and near its faces, edges and corners (within a
// few mm either side, and exactly on them) and far outside; a rotated and shifted box.
TEST(CellGeometry, BoxSignedDistanceMatchesExactReference) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Isometry3d X = rotated_shifted_pose();
  const Eigen::Vector3d h(0.3, 0.2, 0.1);
  const double offsets[] = {-0.05, -0.003, -1e-6, 0.0, 1e-6, 0.003, 0.05};
  const auto sign = [&] { return u(rng) < 0.0 ? -1.0 : 1.0; };
  const auto off = [&] { return offsets[static_cast<std::size_t>(rng() % 7)]; };
  BranchCount n;
  const auto check = [&](const Eigen::Vector3d& q, const char* what) {
    n.check(ref_box(q, h), cfik::cell::point_box_signed_distance(X * q, X, h), what, q);
  };
  for (int k = 0; k < 400; ++k) check(Eigen::Vector3d(u(rng) * h.x(), u(rng) * h.y(), u(rng) * h.z()), "inside");
  for (int k = 0; k < 150; ++k) {  // faces: one coordinate at +-(h + offset)
    Eigen::Vector3d q(u(rng) * h.x(), u(rng) * h.y(), u(rng) * h.z());
    const int f = static_cast<int>(rng() % 3);
    q[f] = sign() * (h[f] + off());
    check(q, "face");
  }
  for (int k = 0; k < 150; ++k) {  // edges: two
    Eigen::Vector3d q(u(rng) * h.x(), u(rng) * h.y(), u(rng) * h.z());
    const int f = static_cast<int>(rng() % 3);
    for (int i : {(f + 1) % 3, (f + 2) % 3}) q[i] = sign() * (h[i] + off());
    check(q, "edge");
  }
  for (int k = 0; k < 100; ++k) {  // corners: all three
    Eigen::Vector3d q;
    for (int i = 0; i < 3; ++i) q[i] = sign() * (h[i] + off());
    check(q, "corner");
  }
  for (int k = 0; k < 200; ++k) check(Eigen::Vector3d(u(rng), u(rng), u(rng)), "far");
  // Known values, by hand: the centre is the smallest half extent deep; beyond a face, an edge
  // and a corner the distance is 0.1, 0.1 * sqrt(2) and 0.1 * sqrt(3).
  check(Eigen::Vector3d::Zero(), "centre");
  EXPECT_NEAR(cfik::cell::point_box_signed_distance(X * Eigen::Vector3d::Zero(), X, h), -0.1, kTol);
  EXPECT_NEAR(cfik::cell::point_box_signed_distance(X * Eigen::Vector3d(0.4, 0.0, 0.0), X, h), 0.1, kTol);
  EXPECT_NEAR(cfik::cell::point_box_signed_distance(X * Eigen::Vector3d(0.4, 0.3, 0.0), X, h), 0.1 * std::sqrt(2.0), kTol);
  EXPECT_NEAR(cfik::cell::point_box_signed_distance(X * Eigen::Vector3d(-0.4, 0.3, -0.2), X, h), 0.1 * std::sqrt(3.0), kTol);
  EXPECT_NEAR(cfik::cell::point_box_signed_distance(X * Eigen::Vector3d(0.25, -0.05, 0.02), X, h), -0.05, kTol);
  // Both branches really ran, the inside one on at least half the points.
  EXPECT_GE(n.inside, 500);
  EXPECT_GE(n.outside, 300);
}

// The same for the cylinder: inside (on the axis too), near the side, the caps and the rims,
// exactly on them, and far outside.
TEST(CellGeometry, CylinderSignedDistanceMatchesExactReference) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Isometry3d X = rotated_shifted_pose();
  const double R = 0.2, L = 0.5;  // radius, half length
  const double offsets[] = {-0.05, -0.003, -1e-6, 0.0, 1e-6, 0.003, 0.05};
  const auto sign = [&] { return u(rng) < 0.0 ? -1.0 : 1.0; };
  const auto off = [&] { return offsets[static_cast<std::size_t>(rng() % 7)]; };
  const auto at = [](double r, double phi, double z) { return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z); };
  const double pi = 3.14159265358979323846;
  BranchCount n;
  const auto check = [&](const Eigen::Vector3d& q, const char* what) {
    n.check(ref_cylinder(q, R, L), cfik::cell::point_cylinder_signed_distance(X * q, X, R, L), what, q);
  };
  for (int k = 0; k < 400; ++k) check(at(R * std::sqrt(0.5 + 0.5 * u(rng)), pi * u(rng), L * u(rng)), "inside");
  for (int k = 0; k < 50; ++k) check(at(0.0, 0.0, L * u(rng)), "axis");
  for (int k = 0; k < 150; ++k) check(at(R + off(), pi * u(rng), L * u(rng)), "side");
  for (int k = 0; k < 150; ++k) check(at(R * std::sqrt(0.5 + 0.5 * u(rng)), pi * u(rng), sign() * (L + off())), "cap");
  for (int k = 0; k < 100; ++k) check(at(R + off(), pi * u(rng), sign() * (L + off())), "rim");
  for (int k = 0; k < 20; ++k) check(at(0.0, 0.0, sign() * (L + 0.3 * (u(rng) + 1.0))), "beyond a cap on the axis");
  for (int k = 0; k < 200; ++k) check(Eigen::Vector3d(u(rng), u(rng), u(rng)), "far");
  EXPECT_GE(n.inside, 500);
  EXPECT_GE(n.outside, 300);
}

TEST(CellGeometry, CylinderSignedDistanceKnownPoints) {
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0.5, 0, 0}, X, 0.2, 0.5), 0.3, 1e-12);
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0, 0, 0.8}, X, 0.2, 0.5), 0.3, 1e-12);
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0.6, 0, 0.9}, X, 0.2, 0.5), std::sqrt(0.4 * 0.4 + 0.4 * 0.4), 1e-12);  // past the rim
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0, 0, 0}, X, 0.2, 0.5), -0.2, 1e-12);
  EXPECT_NEAR(cfik::cell::point_cylinder_signed_distance({0.1, 0, 0.45}, X, 0.2, 0.5), -0.05, 1e-12);
}
