// psi for sphere pairs (cfik/vo/sphere_sphere.hpp) against oracles written here from the
// definition VO = { v : exists t in [0, tau], ||t v - c|| <= R } alone, never from the cone
// geometry the implementation uses.
//
//   SignMatchesSampledMembership  sign of psi vs membership by dense sampling of t (10^5 cases in
//                                 release). Undecidable cases are excluded by a stated margin.
//   ValueMatchesBruteForceDistance  |psi| vs a numerical distance search in velocity space.
//   OneLipschitzInVelocity        a signed distance is 1-Lipschitz: |psi(v1) - psi(v2)| <= |v1-v2|.
//   GradientsMatchFiniteDifferences  d_dv and d_dc vs central differences (non-overlap, overlap).
//   Overlap*                      the overlap rule: positive, pushes apart, d_dv along c.
//   DegenerateInputsAreFinite     v_rel = 0, v_rel along c, tiny R, huge speeds, touching, c = 0.
//   FloatAgreesWithDouble         the float instantiation against the double one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "cfik/vo/sphere_sphere.hpp"
#include "vo_testing.hpp"

namespace {

using cfik_test::Rng;
using cfik_test::V3;
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- oracles (definition only)

// Hot loops use plain doubles: Eigen expressions are very slow in the unoptimised sanitizer build.

// min over t in [0, tau] of ||t v - c||, exactly (the quadratic in t, clamped).
double min_dist_exact(const V3& c, const V3& v, double tau) {
  const double vx = v.x(), vy = v.y(), vz = v.z(), cx = c.x(), cy = c.y(), cz = c.z();
  const double vv = vx * vx + vy * vy + vz * vz;
  double t = vv > 0.0 ? (vx * cx + vy * cy + vz * cz) / vv : 0.0;
  t = std::fmin(std::fmax(t, 0.0), tau);
  const double dx = t * vx - cx, dy = t * vy - cy, dz = t * vz - cz;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
bool member_exact(const V3& c, double R, const V3& v, double tau) {
  return min_dist_exact(c, v, tau) <= R;
}

// min over N equally spaced samples of t in [0, tau] of ||t v - c||.
double min_dist_sampled(const V3& c, const V3& v, double tau, int n) {
  const double vx = v.x(), vy = v.y(), vz = v.z(), cx = c.x(), cy = c.y(), cz = c.z();
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const double t = tau * static_cast<double>(k) / static_cast<double>(n - 1);
    const double dx = t * vx - cx, dy = t * vy - cy, dz = t * vz - cz;
    best = std::fmin(best, dx * dx + dy * dy + dz * dz);
  }
  return std::sqrt(best);
}

template <typename F>
double golden_min(F f, double a, double b, int iters) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iters; ++i) {
    if (f1 < f2) {
      b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = f(x1);
    } else {
      a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = f(x2);
    }
  }
  return std::fmin(f1, f2);
}

// Distance from v (outside VO) to VO: VO is the union of the balls B(c / t, R / t), t in (0, tau],
// and the distance to a union is the least distance to its members: (||t v - c|| - R) / t.
double outside_distance(const V3& c, double R, const V3& v, double tau) {
  auto f = [&](double t) {
    const double dx = t * v.x() - c.x(), dy = t * v.y() - c.y(), dz = t * v.z() - c.z();
    return (std::sqrt(dx * dx + dy * dy + dz * dz) - R) / t;
  };
#if defined(NDEBUG) && !defined(CFIK_TEST_EMULATED)  // vo_testing.hpp: the case counts
  const int m = 4000;
#else
  const int m = 1000;
#endif
  int best_k = 1;
  double best = f(tau / m);
  for (int k = 2; k <= m; ++k) {
    const double val = f(tau * k / m);
    if (val < best) { best = val; best_k = k; }
  }
  const double a = tau * std::fmax(best_k - 1.0, 0.5) / m;
  const double b = tau * std::min(best_k + 1, m) / m;
  return std::fmin(best, golden_min(f, a, b, 80));
}

// Distance from v (inside VO) to the boundary: the exit distance along rays in the plane of c and
// v (VO is symmetric about the c axis), least over a direction grid, refined by golden section.
// VO is convex, so along a ray from an inside point membership is one interval: bisection.
double exit_distance(const V3& c, double R, const V3& v, double tau, const V3& d, double cap) {
  auto member_at = [&](double lambda) {
    const V3 w(v.x() + lambda * d.x(), v.y() + lambda * d.y(), v.z() + lambda * d.z());
    return member_exact(c, R, w, tau);
  };
  double lo = 0.0, hi = R / tau;
  while (member_at(hi)) {
    lo = hi;
    hi *= 2.0;
    if (hi > cap) return cap;
  }
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (member_at(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
double inside_distance(const V3& c, double R, const V3& v, double tau) {
  const V3 e1 = c.normalized();
  V3 e2 = v - v.dot(e1) * e1;
  if (e2.norm() < 1e-12) e2 = e1.unitOrthogonal(); else e2.normalize();
  const double cap = 1e3 * (c.norm() / tau + v.norm() + 1.0);
  auto f = [&](double phi) {
    return exit_distance(c, R, v, tau, std::cos(phi) * e1 + std::sin(phi) * e2, cap);
  };
  const int k_dirs = 256;
  int best_k = 0;
  double best = f(0.0);
  for (int k = 1; k < k_dirs; ++k) {
    const double val = f(2.0 * kPi * k / k_dirs);
    if (val < best) { best = val; best_k = k; }
  }
  const double step = 2.0 * kPi / k_dirs;
  return std::fmin(best, golden_min(f, best_k * step - step, best_k * step + step, 60));
}

double brute_signed_distance(const V3& c, double R, const V3& v, double tau) {
  return member_exact(c, R, v, tau) ? inside_distance(c, R, v, tau)
                                    : -outside_distance(c, R, v, tau);
}

// ---------------------------------------------------------------- random cases

struct Case {
  V3 c;
  double R;
  V3 v;
  double tau;
};

// Non-overlapping pairs; velocities from three generators so that both sides of the cap and the
// cone side are well covered.
Case random_case(Rng& rng, double min_ratio = 1.02) {
  Case k;
  k.R = rng.uniform(0.02, 0.6);
  k.tau = rng.uniform(0.1, 3.0);
  k.c = rng.unit() * rng.uniform(min_ratio * k.R, 3.0);
  const double scale = k.c.norm() / k.tau;
  switch (rng.integer(0, 2)) {
    case 0: k.v = rng.in_ball(2.5 * scale); break;                       // anywhere
    case 1: k.v = k.c / k.tau + rng.in_ball(2.0 * k.R / k.tau); break;   // around the cut-off sphere
    default: {                                                           // around the cone side
      const double sin_a = k.R / k.c.norm();
      const double cos_a = std::sqrt(1.0 - sin_a * sin_a);
      const V3 e1 = k.c.normalized();
      const V3 e2 = rng.unit().cross(e1).normalized();
      const V3 gen = cos_a * e1 + sin_a * e2;
      k.v = gen * rng.uniform(0.0, 3.0 * scale) + rng.in_ball(0.3 * k.R / k.tau);
    }
  }
  return k;
}

cfik::vo::PsiPair<double> psi(const Case& k) { return cfik::vo::sphere_sphere<double>(k.c, k.R, k.v, k.tau); }

// ---------------------------------------------------------------- tests

TEST(SphereSphere, SignMatchesSampledMembership) {
  // Sampling t with spacing dt finds a sample within dt / 2 of the true minimiser, and ||t v - c||
  // is ||v||-Lipschitz in t, so   true_min <= sampled_min <= true_min + ||v|| dt / 2.
  // Decided inside: sampled_min < R - 1e-9.  Decided outside: sampled_min - ||v|| dt / 2 > R + 1e-9.
  // Otherwise the case is excluded (counted, and required to be rare).
  Rng rng(11);
  const int n_samples = 2000;
  int inside = 0, outside = 0, excluded = 0, wrong = 0;
  for (int i = 0; i < cfik_test::kSignCases; ++i) {
    const Case k = random_case(rng, 1.0);
    const double dt = k.tau / (n_samples - 1);
    const double sampled = min_dist_sampled(k.c, k.v, k.tau, n_samples);
    const double slack = k.v.norm() * dt * 0.5;
    const auto p = psi(k);
    ASSERT_FALSE(p.overlap);
    if (sampled < k.R - 1e-9) {
      ++inside;
      if (!(p.value > 0.0)) ++wrong;
    } else if (sampled - slack > k.R + 1e-9) {
      ++outside;
      if (!(p.value < 0.0)) ++wrong;
    } else {
      ++excluded;
    }
  }
  std::printf("sphere/sphere sign: %d inside, %d outside, %d excluded (margin ||v|| dt / 2 + 1e-9)\n",
              inside, outside, excluded);
  EXPECT_EQ(wrong, 0);
  // The counts only show that both signs were sampled: random geometry, not chaotic (a change in
  // rounding moves only cases within 1e-9 of the boundary). Inside is 23.6% (16 seeds of 100,000
  // cases); of 128 seeds of the 1,200 cases of the sanitizer and qemu builds, 226 to 314 (mean
  // 281, sd 13; seed 11 gives 270): more than a fifth failed for one. A tenth is 12 sd below.
  EXPECT_GT(inside, cfik_test::kSignCases / 10);
  EXPECT_GT(outside, cfik_test::kSignCases / 5);
  EXPECT_LT(excluded, cfik_test::kSignCases / 50);
}

TEST(SphereSphere, ValueMatchesBruteForceDistance) {
  // Tolerance 1e-7 m/s + 1e-7 relative: the oracle's bisection and golden-section searches are
  // converged far below that.
  Rng rng(12);
  double worst = 0.0;
  int n_in = 0, n_out = 0;
  for (int i = 0; i < cfik_test::kValueCases; ++i) {
    const Case k = random_case(rng);
    const double brute = brute_signed_distance(k.c, k.R, k.v, k.tau);
    const double value = psi(k).value;
    (brute > 0.0 ? n_in : n_out)++;
    const double tol = 1e-7 * (1.0 + std::fabs(brute));
    worst = std::fmax(worst, std::fabs(value - brute) / (1.0 + std::fabs(brute)));
    ASSERT_NEAR(value, brute, tol) << "case " << i << " c=" << k.c.transpose() << " R=" << k.R
                                   << " v=" << k.v.transpose() << " tau=" << k.tau;
  }
  std::printf("sphere/sphere value: %d inside, %d outside, worst relative error %.3g\n", n_in,
              n_out, worst);
  // Both signs were sampled: random geometry, not chaotic. Inside is about 24%: of 128 seeds of
  // the 100 cases of the sanitizer and qemu builds, 11 to 36 (mean 23.9, sd 4.2; seed 12 gives
  // 28), so more than a fifth failed for 25 of them. More than a twentieth is 4.3 sd below the
  // mean (binomial P(at most 5) about 5e-7). With 4,000 cases: 916 to 992 (16 seeds).
  EXPECT_GT(n_in, cfik_test::kValueCases / 20);
  EXPECT_GT(n_out, cfik_test::kValueCases / 5);
}

TEST(SphereSphere, CapFormulaOfThePaperWhereItApplies) {
  // Points straight in front of the cut-off sphere's centre (between the apex and c / tau, on the
  // axis): the closest boundary point is on the cap, psi = R / tau - ||v - c / tau|| (Eq. 35 fixed).
  Rng rng(13);
  for (int i = 0; i < 1000; ++i) {
    Case k = random_case(rng);
    const V3 w = k.c / k.tau;
    k.v = w * rng.uniform(0.0, 1.0);
    EXPECT_NEAR(psi(k).value, k.R / k.tau - (k.v - w).norm(), 1e-12 * (1.0 + w.norm()));
  }
}

TEST(SphereSphere, OneLipschitzInVelocity) {
  Rng rng(14);
  for (int i = 0; i < cfik_test::kGradCases; ++i) {
    const Case k = random_case(rng, 1.0);
    Case k2 = k;
    const V3 dv = rng.in_ball(0.5 * k.R / k.tau);
    k2.v += dv;
    EXPECT_LE(std::fabs(psi(k).value - psi(k2).value), dv.norm() * (1.0 + 1e-9) + 1e-12);
  }
}

// Central differences with step h and h / 2; where they disagree a kink lies within h and the
// case is skipped (counted). Elsewhere the analytic gradient must match.
struct FdResult {
  int checked = 0;
  int skipped = 0;
};
template <typename F>
void check_gradient(F f, const V3& x0, const V3& analytic, double h, FdResult& r, const char* what,
                    int case_id) {
  V3 fd1, fd2;
  for (int j = 0; j < 3; ++j) {
    V3 e = V3::Zero();
    e[j] = 1.0;
    fd1[j] = (f(x0 + h * e) - f(x0 - h * e)) / (2.0 * h);
    fd2[j] = (f(x0 + 0.5 * h * e) - f(x0 - 0.5 * h * e)) / h;
  }
  const double scale = 1.0 + fd2.norm();
  if ((fd1 - fd2).norm() > 1e-5 * scale) {
    ++r.skipped;
    return;
  }
  ++r.checked;
  EXPECT_LT((fd2 - analytic).norm(), 1e-5 * scale)
      << what << " case " << case_id << " fd=" << fd2.transpose() << " analytic=" << analytic.transpose();
}

TEST(SphereSphere, GradientsMatchFiniteDifferences) {
  Rng rng(15);
  FdResult rv, rc;
  for (int i = 0; i < cfik_test::kGradCases; ++i) {
    const Case k = random_case(rng, 1.05);
    const auto p = psi(k);
    const double h = 1e-6 * (1.0 + k.v.norm());
    check_gradient([&](const V3& v) { return cfik::vo::sphere_sphere<double>(k.c, k.R, v, k.tau).value; },
                   k.v, p.d_dv, h, rv, "d_dv", i);
    check_gradient([&](const V3& c) { return cfik::vo::sphere_sphere<double>(c, k.R, k.v, k.tau).value; },
                   k.c, p.d_dc, 1e-6, rc, "d_dc", i);
  }
  std::printf("sphere/sphere gradients: d_dv %d checked %d skipped, d_dc %d checked %d skipped\n",
              rv.checked, rv.skipped, rc.checked, rc.skipped);
  EXPECT_LT(rv.skipped + rc.skipped, cfik_test::kGradCases / 25);
}

TEST(SphereSphere, OverlapRule) {
  Rng rng(16);
  FdResult rv, rc;
  for (int i = 0; i < cfik_test::kGradCases; ++i) {
    const double R = rng.uniform(0.02, 0.6);
    const double tau = rng.uniform(0.1, 3.0);
    const V3 c = rng.unit() * rng.uniform(0.0, 0.999) * R;
    const double speed = std::pow(10.0, rng.uniform(-3.0, 3.0));
    const V3 v = rng.unit() * speed;
    const auto p = cfik::vo::sphere_sphere<double>(c, R, v, tau);
    ASSERT_TRUE(p.overlap);
    ASSERT_TRUE(std::isfinite(p.value));
    EXPECT_GT(p.value, 0.0);
    const V3 c_hat = c.normalized();
    EXPECT_LT(p.d_dc.dot(c_hat), 0.0) << "must push the centres apart";
    EXPECT_GT(p.d_dv.dot(c_hat), 0.0) << "closing speed must raise psi";
    EXPECT_LT(p.d_dv.cross(c_hat).norm(), 1e-12 * (1.0 + p.d_dv.norm()));
    if (c.norm() > 0.05 * R && c.norm() < 0.95 * R && speed < 100.0) {
      check_gradient([&](const V3& vv) { return cfik::vo::sphere_sphere<double>(c, R, vv, tau).value; },
                     v, p.d_dv, 1e-6, rv, "overlap d_dv", i);
      check_gradient([&](const V3& cc) { return cfik::vo::sphere_sphere<double>(cc, R, v, tau).value; },
                     c, p.d_dc, 1e-7 * R, rc, "overlap d_dc", i);
    }
  }
  std::printf("overlap gradients: d_dv %d checked %d skipped, d_dc %d checked %d skipped\n",
              rv.checked, rv.skipped, rc.checked, rc.skipped);
  EXPECT_GT(rv.checked, cfik_test::kGradCases / 4);
  EXPECT_EQ(rv.skipped + rc.skipped, 0);
}

TEST(SphereSphere, OverlapIsPositiveEvenWhenSeparatingFast) {
  const V3 c(0.1, 0.0, 0.0);
  for (double speed : {0.0, 1.0, 1e3, 1e6, 1e12}) {
    const auto p = cfik::vo::sphere_sphere<double>(c, 0.2, V3(-speed, 0.0, 0.0), 2.0);
    EXPECT_TRUE(p.overlap);
    EXPECT_GT(p.value, 0.0) << speed;
    EXPECT_TRUE(p.d_dv.allFinite() && p.d_dc.allFinite());
    const auto pf = cfik::vo::sphere_sphere<float>(c.cast<float>(), 0.2f,
                                                   Eigen::Vector3f(-static_cast<float>(speed), 0.f, 0.f), 2.0f);
    EXPECT_GT(pf.value, 0.0f) << speed;
  }
  // Deeper penetration gives a larger value at the same velocity.
  const V3 v(0.3, -0.2, 0.1);
  double prev = 0.0;
  for (double d : {0.19, 0.15, 0.1, 0.05, 0.01}) {
    const double value = cfik::vo::sphere_sphere<double>(V3(d, 0.0, 0.0), 0.2, v, 2.0).value;
    EXPECT_GT(value, prev);
    prev = value;
  }
}

template <typename T>
void expect_finite(const cfik::vo::PsiPair<T>& p, const char* what) {
  EXPECT_TRUE(std::isfinite(static_cast<double>(p.value))) << what;
  EXPECT_TRUE(p.d_dv.allFinite()) << what;
  EXPECT_TRUE(p.d_dc.allFinite()) << what;
}

template <typename T>
void degenerate_cases() {
  using Vec = Eigen::Matrix<T, 3, 1>;
  const Vec c(T(1), T(0.5), T(-0.25));
  const Vec c_hat = c.normalized();
  const T R = T(0.2), tau = T(2);
  // v_rel = 0: outside, psi = (R - ||c||) / tau.
  const auto p0 = cfik::vo::sphere_sphere<T>(c, R, Vec::Zero(), tau);
  expect_finite(p0, "v = 0");
  EXPECT_NEAR(static_cast<double>(p0.value), static_cast<double>((R - c.norm()) / tau), 1e-6);
  // v_rel along c, on both sides, through the cap and beyond the centre, and huge.
  for (T k : {T(-10), T(0), T(0.3), T(0.5), T(1) / tau, T(0.7), T(10), T(1e6)}) {
    expect_finite(cfik::vo::sphere_sphere<T>(c, R, Vec(k * c), tau), "v along c");
    expect_finite(cfik::vo::sphere_sphere<T>(c, R, Vec(k * c_hat), tau), "v along c_hat");
  }
  // Exactly at the cut-off sphere's centre.
  expect_finite(cfik::vo::sphere_sphere<T>(c, R, Vec(c / tau), tau), "v = c / tau");
  // Tiny R.
  for (T r : {T(1e-6), T(1e-12), T(1e-30)}) {
    expect_finite(cfik::vo::sphere_sphere<T>(c, r, Vec(c / tau), tau), "tiny R, centre");
    expect_finite(cfik::vo::sphere_sphere<T>(c, r, Vec(T(0.1), T(-3), T(2)), tau), "tiny R");
  }
  // Huge speeds.
  for (T s : {T(1e3), T(1e6), T(1e9)}) {
    expect_finite(cfik::vo::sphere_sphere<T>(c, R, Vec(s, -s, T(0.5) * s), tau), "huge speed");
    expect_finite(cfik::vo::sphere_sphere<T>(c, R, Vec(s * c_hat), tau), "huge speed along c");
  }
  // Touching (||c|| = R) and just outside it.
  const Vec touch = c_hat * R;
  expect_finite(cfik::vo::sphere_sphere<T>(touch, R, Vec(T(0.1), T(0.2), T(0.3)), tau), "touching");
  expect_finite(cfik::vo::sphere_sphere<T>(Vec(touch * (T(1) + Eigen::NumTraits<T>::epsilon())), R,
                                           Vec(T(0.1), T(0.2), T(0.3)), tau), "just touching");
  // Concentric and nearly concentric.
  expect_finite(cfik::vo::sphere_sphere<T>(Vec::Zero(), R, Vec(T(1), T(0), T(0)), tau), "c = 0");
  expect_finite(cfik::vo::sphere_sphere<T>(Vec::Zero(), R, Vec::Zero(), tau), "c = 0, v = 0");
  expect_finite(cfik::vo::sphere_sphere<T>(Vec(T(1e-30), T(0), T(0)), R, Vec(T(0), T(1), T(0)), tau),
                "c tiny");
  EXPECT_GT(cfik::vo::sphere_sphere<T>(Vec::Zero(), R, Vec::Zero(), tau).value, T(0));
}

TEST(SphereSphere, DegenerateInputsAreFinite) {
  degenerate_cases<double>();
  degenerate_cases<float>();
}

TEST(SphereSphere, FloatAgreesWithDouble) {
  Rng rng(17);
  for (int i = 0; i < cfik_test::kGradCases; ++i) {
    const Case k = random_case(rng);
    const auto pd = psi(k);
    const auto pf = cfik::vo::sphere_sphere<float>(k.c.cast<float>(), static_cast<float>(k.R),
                                                   k.v.cast<float>(), static_cast<float>(k.tau));
    const double scale = k.v.norm() + k.c.norm() / k.tau;
    EXPECT_NEAR(static_cast<double>(pf.value), pd.value, 2e-5 * scale);
  }
}

}  // namespace
