// psi of a moving sphere against static boxes and cylinders (cfik/vo/sphere_box.hpp,
// cfik/vo/sphere_cylinder.hpp), against point-shape distances written here independently
// (closest point by clamping), never the implementation's signed-distance functors.
//
//   *SignMatchesSampledMembership   sign of psi vs dense sampling of t (10^5 cases per shape in
//                                   release); undecidable cases excluded by a stated margin.
//   *ValueMatchesDenseMinimisation  value vs (r - min_t sd) / tau, min by a dense grid + golden
//                                   section on the oracle's signed distance.
//   *GradientsMatchFiniteDifferences  d_dp and d_dv vs central differences, away from kinks.
//   *Degenerate                     v = 0, centre / axis points, huge speeds, tiny r: finite.
//   FloatAgreesWithDouble
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "cfik/vo/sphere_box.hpp"
#include "cfik/vo/sphere_cylinder.hpp"
#include "vo_testing.hpp"

namespace {

using cfik_test::Rng;
using cfik_test::V3;
using M3 = Eigen::Matrix3d;

// ---------------------------------------------------------------- oracles

struct Shape {
  bool is_box = true;
  cfik::Pose<double> X_BO;
  V3 half = V3::Ones();  // box
  double radius = 0.0;   // cylinder
  double half_len = 0.0;
};

// Closest point of the shape to x (frame O), by clamping; returns the distance. Plain doubles:
// Eigen expressions are very slow in the unoptimised sanitizer build.
double distance_O(const Shape& s, double x, double y, double z) {
  double qx = x, qy = y, qz;
  if (s.is_box) {
    const double* h = s.half.data();
    qx = std::fmin(std::fmax(x, -h[0]), h[0]);
    qy = std::fmin(std::fmax(y, -h[1]), h[1]);
    qz = std::fmin(std::fmax(z, -h[2]), h[2]);
  } else {
    const double rxy = std::sqrt(x * x + y * y);
    if (rxy > s.radius) {
      qx = x * (s.radius / rxy);
      qy = y * (s.radius / rxy);
    }
    qz = std::fmin(std::fmax(z, -s.half_len), s.half_len);
  }
  return std::sqrt((x - qx) * (x - qx) + (y - qy) * (y - qy) + (z - qz) * (z - qz));
}
// Signed distance of a point x given in O: outside the distance to the closest point, inside minus
// the depth below the nearest face (box) or the lateral surface / caps (cylinder).
double signed_distance_O(const Shape& s, double x, double y, double z) {
  const double d = distance_O(s, x, y, z);
  if (d > 0.0) return d;
  if (s.is_box) {
    return -std::fmin(s.half.x() - std::fabs(x),
                      std::fmin(s.half.y() - std::fabs(y), s.half.z() - std::fabs(z)));
  }
  return -std::fmin(s.radius - std::sqrt(x * x + y * y), s.half_len - std::fabs(z));
}
V3 to_O(const Shape& s, const V3& p_B) { return s.X_BO.R.transpose() * (p_B - s.X_BO.p); }
double distance_B(const Shape& s, const V3& p_B) {
  const V3 x = to_O(s, p_B);
  return distance_O(s, x.x(), x.y(), x.z());
}

struct Case {
  Shape shape;
  V3 p;
  double r;
  V3 v;
  double tau;
};

Case random_case(Rng& rng, bool box) {
  Case k;
  k.shape.is_box = box;
  k.shape.X_BO.R = rng.rotation();
  k.shape.X_BO.p = rng.in_ball(0.5);
  if (box) {
    k.shape.half = V3(rng.uniform(0.05, 0.8), rng.uniform(0.05, 0.8), rng.uniform(0.05, 0.8));
  } else {
    k.shape.radius = rng.uniform(0.05, 0.5);
    k.shape.half_len = rng.uniform(0.05, 0.8);
  }
  k.r = rng.uniform(0.02, 0.3);
  k.tau = rng.uniform(0.1, 3.0);
  k.p = k.shape.X_BO.p + rng.in_ball(2.5);
  if (rng.integer(0, 1) == 0) {
    k.v = rng.in_ball(2.0);
  } else {  // aimed at a point near the shape, arriving before or after tau
    const V3 target = k.shape.X_BO.p + rng.in_ball(1.0);
    k.v = (target - k.p) / (k.tau * rng.uniform(0.3, 2.0));
  }
  return k;
}

cfik::vo::PsiStatic<double> psi(const Case& k, const V3& p, const V3& v) {
  if (k.shape.is_box) return cfik::vo::sphere_box<double>(p, k.r, v, k.shape.X_BO, k.shape.half, k.tau);
  return cfik::vo::sphere_cylinder<double>(p, k.r, v, k.shape.X_BO, k.shape.radius, k.shape.half_len, k.tau);
}
cfik::vo::PsiStatic<double> psi(const Case& k) { return psi(k, k.p, k.v); }

const char* name(bool box) { return box ? "box" : "cylinder"; }

// ---------------------------------------------------------------- sign

void sign_test(bool box, std::uint64_t seed) {
  // true_min <= sampled_min <= true_min + ||v|| dt / 2 (the distance is ||v||-Lipschitz in t).
  // Decided inside: sampled_min < r - 1e-9; decided outside: sampled_min - ||v|| dt / 2 > r + 1e-9.
  Rng rng(seed);
  const int n_samples = 1000;
  int inside = 0, outside = 0, excluded = 0, wrong = 0, overlap_wrong = 0;
  for (int i = 0; i < cfik_test::kSignCases; ++i) {
    const Case k = random_case(rng, box);
    const double dt = k.tau / (n_samples - 1);
    // Sampled in the shape's frame (the distance is invariant under the rigid change of frame).
    const V3 p_O = k.shape.X_BO.R.transpose() * (k.p - k.shape.X_BO.p);
    const V3 v_O = k.shape.X_BO.R.transpose() * k.v;
    double sampled = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n_samples; ++j) {
      const double t = j * dt;
      sampled = std::fmin(sampled, distance_O(k.shape, p_O.x() + t * v_O.x(), p_O.y() + t * v_O.y(),
                                              p_O.z() + t * v_O.z()));
    }
    const double slack = k.v.norm() * dt * 0.5;
    const auto p = psi(k);
    if (sampled < k.r - 1e-9) {
      ++inside;
      if (!(p.value > 0.0)) ++wrong;
    } else if (sampled - slack > k.r + 1e-9) {
      ++outside;
      if (!(p.value < 0.0)) ++wrong;
    } else {
      ++excluded;
    }
    const double d0 = distance_B(k.shape, k.p);
    if (std::fabs(d0 - k.r) > 1e-9 && p.overlap != (d0 < k.r)) ++overlap_wrong;
  }
  std::printf("sphere/%s sign: %d inside, %d outside, %d excluded (margin ||v|| dt / 2 + 1e-9)\n",
              name(box), inside, outside, excluded);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(overlap_wrong, 0);
  EXPECT_GT(inside, cfik_test::kSignCases / 10);
  EXPECT_GT(outside, cfik_test::kSignCases / 10);
  EXPECT_LT(excluded, cfik_test::kSignCases / 50);
}

TEST(SphereBox, SignMatchesSampledMembership) { sign_test(true, 21); }
TEST(SphereCylinder, SignMatchesSampledMembership) { sign_test(false, 22); }

// ---------------------------------------------------------------- value

void value_test(bool box, std::uint64_t seed) {
  Rng rng(seed);
  double worst = 0.0;
  for (int i = 0; i < cfik_test::kValueCases * 5; ++i) {
    const Case k = random_case(rng, box);
    const V3 p_O = to_O(k.shape, k.p);
    const V3 v_O = k.shape.X_BO.R.transpose() * k.v;
    auto f = [&](double t) {
      return signed_distance_O(k.shape, p_O.x() + t * v_O.x(), p_O.y() + t * v_O.y(), p_O.z() + t * v_O.z());
    };
    const int m = 400;
    int best_j = 0;
    double best = f(0.0);
    for (int j = 1; j <= m; ++j) {
      const double val = f(k.tau * j / m);
      if (val < best) { best = val; best_j = j; }
    }
    // Golden section on the convex t -> sd(p + t v) around the best grid point.
    double a = k.tau * std::max(best_j - 1, 0) / m, b = k.tau * std::min(best_j + 1, m) / m;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 100; ++it) {
      const double x1 = b - g * (b - a), x2 = a + g * (b - a);
      (f(x1) < f(x2) ? b : a) = (f(x1) < f(x2) ? x2 : x1);
    }
    best = std::fmin(best, f(0.5 * (a + b)));
    const double brute = (k.r - best) / k.tau;
    const double value = psi(k).value;
    worst = std::fmax(worst, std::fabs(value - brute));
    ASSERT_NEAR(value, brute, 1e-8 * (1.0 + k.v.norm())) << name(box) << " case " << i;
  }
  std::printf("sphere/%s value: worst absolute error %.3g m/s\n", name(box), worst);
}

TEST(SphereBox, ValueMatchesDenseMinimisation) { value_test(true, 23); }
TEST(SphereCylinder, ValueMatchesDenseMinimisation) { value_test(false, 24); }

// ---------------------------------------------------------------- gradients

struct FdCount {
  int checked = 0;
  int skipped = 0;
};
template <typename F>
void check_gradient(F f, const V3& x0, const V3& analytic, double h, FdCount& r, const char* what, int id) {
  V3 fd1, fd2;
  for (int j = 0; j < 3; ++j) {
    V3 e = V3::Zero();
    e[j] = 1.0;
    fd1[j] = (f(x0 + h * e) - f(x0 - h * e)) / (2.0 * h);
    fd2[j] = (f(x0 + 0.5 * h * e) - f(x0 - 0.5 * h * e)) / h;
  }
  const double scale = 1.0 + fd2.norm();
  if ((fd1 - fd2).norm() > 1e-5 * scale) {  // a kink within h: not a smooth point
    ++r.skipped;
    return;
  }
  ++r.checked;
  EXPECT_LT((fd2 - analytic).norm(), 2e-5 * scale)
      << what << " case " << id << " fd=" << fd2.transpose() << " analytic=" << analytic.transpose();
}

void gradient_test(bool box, std::uint64_t seed) {
  Rng rng(seed);
  FdCount rp, rv;
  int interior_min = 0;
  for (int i = 0; i < cfik_test::kGradCases; ++i) {
    const Case k = random_case(rng, box);
    const auto p = psi(k);
    if (p.t_closest_s > 0.0 && p.t_closest_s < k.tau) ++interior_min;
    check_gradient([&](const V3& pp) { return psi(k, pp, k.v).value; }, k.p, p.d_dp, 1e-6, rp, "d_dp", i);
    check_gradient([&](const V3& vv) { return psi(k, k.p, vv).value; }, k.v, p.d_dv, 1e-6, rv, "d_dv", i);
  }
  std::printf("sphere/%s gradients: d_dp %d checked %d skipped, d_dv %d checked %d skipped; "
              "%d interior minima\n", name(box), rp.checked, rp.skipped, rv.checked, rv.skipped,
              interior_min);
  EXPECT_LT(rp.skipped + rv.skipped, cfik_test::kGradCases / 25);
  EXPECT_GT(interior_min, cfik_test::kGradCases / 5);
}

TEST(SphereBox, GradientsMatchFiniteDifferences) { gradient_test(true, 25); }
TEST(SphereCylinder, GradientsMatchFiniteDifferences) { gradient_test(false, 26); }

TEST(SphereBox, GradientAtAnInsideKinkIsTheWeightedFaceNormal) {
  // Box |x| <= 1, |y| <= 0.5, |z| <= 2; path p + t v, p = (-3, 0.1, 0), v = (3, 0.05, 0), tau = 2.
  // Inside, sd = max(-x - 1, y - 0.5) on this path; the two pieces (slopes -3 and 0.05) meet at
  // t* = 2.4 / 3.05, min sd = -0.4 + 0.05 t*. The envelope gradient is the slope-weighted mix of
  // the two face normals: d min_sd / d p = (-0.05, 3, 0) / 3.05, and d / d v = t* times that.
  cfik::Pose<double> X;
  const V3 half(1.0, 0.5, 2.0);
  const double tau = 2.0, r = 0.1, t_star = 2.4 / 3.05;
  const auto p = cfik::vo::sphere_box<double>(V3(-3.0, 0.1, 0.0), r, V3(3.0, 0.05, 0.0), X, half, tau);
  EXPECT_NEAR(p.t_closest_s, t_star, 1e-9);
  EXPECT_NEAR(p.value, (r - (-0.4 + 0.05 * t_star)) / tau, 1e-12);
  const V3 d_min_sd_dp = V3(-0.05, 3.0, 0.0) / 3.05;
  EXPECT_LT((p.d_dp + d_min_sd_dp / tau).norm(), 1e-9);
  EXPECT_LT((p.d_dv + t_star * d_min_sd_dp / tau).norm(), 1e-9);
  // A flat minimum: along x at y = 0.1 with no y motion, min sd = -0.4 wherever |x| <= 0.6, so psi
  // does not depend on p.x and rises as |y| drops.
  const auto q = cfik::vo::sphere_box<double>(V3(-3.0, 0.1, 0.0), r, V3(3.0, 0.0, 0.0), X, half, tau);
  EXPECT_NEAR(q.value, (r + 0.4) / tau, 1e-12);
  EXPECT_NEAR(q.d_dp.x(), 0.0, 1e-12);
  EXPECT_NEAR(q.d_dp.y(), -1.0 / tau, 1e-12);
}

// ---------------------------------------------------------------- degenerate inputs

template <typename T>
void expect_finite(const cfik::vo::PsiStatic<T>& p, const char* what) {
  EXPECT_TRUE(std::isfinite(static_cast<double>(p.value))) << what;
  EXPECT_TRUE(p.d_dp.allFinite()) << what;
  EXPECT_TRUE(p.d_dv.allFinite()) << what;
}

template <typename T>
void degenerate() {
  using Vec = Eigen::Matrix<T, 3, 1>;
  cfik::Pose<T> X;
  X.p = Vec(T(0.2), T(-0.1), T(0.3));
  const Vec half(T(0.3), T(0.2), T(0.1));
  const T r = T(0.05), tau = T(2);
  const Vec points[] = {X.p, Vec(X.p + Vec(T(0), T(0), T(0.5))), Vec(X.p + Vec(T(0.3), T(0.2), T(0.1))),
                        Vec(T(3), T(3), T(3))};
  const Vec vels[] = {Vec::Zero(), Vec(T(1), T(0), T(0)), Vec(T(1e6), T(-1e6), T(1e6)),
                      Vec(T(0), T(0), T(-1e9)), Vec(T(1e-20), T(0), T(0))};
  for (const Vec& p : points) {
    for (const Vec& v : vels) {
      for (T rr : {r, T(1e-12)}) {
        expect_finite(cfik::vo::sphere_box<T>(p, rr, v, X, half, tau), "box");
        expect_finite(cfik::vo::sphere_cylinder<T>(p, rr, v, X, T(0.2), T(0.3), tau), "cylinder");
      }
    }
  }
  // v = 0: the closest approach is now, value = (r - sd(p)) / tau.
  const auto at_rest = cfik::vo::sphere_box<T>(Vec(T(1.5), T(-0.1), T(0.3)), r, Vec::Zero(), X, half, tau);
  EXPECT_NEAR(static_cast<double>(at_rest.value), (0.05 - 1.0) / 2.0, 1e-5);
  EXPECT_EQ(at_rest.t_closest_s, T(0));
  // At the box centre: deep overlap.
  const auto centre = cfik::vo::sphere_box<T>(X.p, r, Vec::Zero(), X, half, tau);
  EXPECT_TRUE(centre.overlap);
  EXPECT_NEAR(static_cast<double>(centre.value), (0.05 + 0.1) / 2.0, 1e-5);
  // On the cylinder's axis, inside.
  const auto axis = cfik::vo::sphere_cylinder<T>(X.p, r, Vec::Zero(), X, T(0.2), T(0.3), tau);
  EXPECT_TRUE(axis.overlap);
  EXPECT_NEAR(static_cast<double>(axis.value), (0.05 + 0.2) / 2.0, 1e-5);
}

TEST(SphereStatic, Degenerate) {
  degenerate<double>();
  degenerate<float>();
}

TEST(SphereStatic, FloatAgreesWithDouble) {
  Rng rng(27);
  for (bool box : {true, false}) {
    for (int i = 0; i < cfik_test::kGradCases; ++i) {
      const Case k = random_case(rng, box);
      const double pd = psi(k).value;
      cfik::Pose<float> Xf;
      Xf.R = k.shape.X_BO.R.cast<float>();
      Xf.p = k.shape.X_BO.p.cast<float>();
      const float pf = box ? cfik::vo::sphere_box<float>(k.p.cast<float>(), float(k.r), k.v.cast<float>(), Xf,
                                                         k.shape.half.cast<float>(), float(k.tau)).value
                           : cfik::vo::sphere_cylinder<float>(k.p.cast<float>(), float(k.r), k.v.cast<float>(),
                                                              Xf, float(k.shape.radius), float(k.shape.half_len),
                                                              float(k.tau)).value;
      EXPECT_NEAR(double(pf), pd, 1e-5 * (1.0 + k.v.norm() + k.p.norm() / k.tau)) << name(box) << i;
    }
  }
}

}  // namespace
