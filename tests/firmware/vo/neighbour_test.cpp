// The speed-aware neighbour region (cfik/vo/neighbour.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cfik/vo/neighbour.hpp"
#include "cfik/vo/sphere_sphere.hpp"
#include "vo_testing.hpp"

namespace {

TEST(Neighbour, FastObstacleOutsideFixedRegionIsIncluded) {
  // r_m = 0.1 m: the paper's region is 5 r = 0.5 m. An obstacle 2 m away at 1.5 m/s can close the
  // gap within tau = 2 s, so it must be considered; it is indeed in the VO.
  const double r_m = 0.1, r_A = 0.1, tau = 2.0, gap = 2.0;
  EXPECT_TRUE(cfik::vo::in_neighbour_region(gap, r_m, 5.0, 1.5, 0.0, tau));
  const Eigen::Vector3d c(gap + r_m + r_A, 0.0, 0.0);           // p_A - p_m
  const Eigen::Vector3d v_rel(1.5, 0.0, 0.0);                   // v_m - v_A, A coming at 1.5 m/s
  EXPECT_GT(cfik::vo::sphere_sphere<double>(c, r_m + r_A, v_rel, tau).value, 0.0);
  // The same obstacle at rest is outside both terms.
  EXPECT_FALSE(cfik::vo::in_neighbour_region(gap, r_m, 5.0, 0.0, 0.0, tau));
  // The sphere's own speed bound counts too.
  EXPECT_TRUE(cfik::vo::in_neighbour_region(gap, r_m, 5.0, 0.0, 1.0, tau));
}

TEST(Neighbour, FixedRegionAndBoundaries) {
  EXPECT_TRUE(cfik::vo::in_neighbour_region(0.4, 0.1, 5.0, 0.0, 0.0, 2.0));
  EXPECT_TRUE(cfik::vo::in_neighbour_region(0.5, 0.1, 5.0, 0.0, 0.0, 2.0));  // exactly on it
  EXPECT_FALSE(cfik::vo::in_neighbour_region(0.50001, 0.1, 5.0, 0.0, 0.0, 2.0));
  EXPECT_TRUE(cfik::vo::in_neighbour_region(-0.05, 0.1, 5.0, 0.0, 0.0, 2.0));  // overlapping
  EXPECT_TRUE(cfik::vo::in_neighbour_region(2.0f, 0.1f, 5.0f, 0.5f, 0.5f, 2.0f));
  EXPECT_FALSE(cfik::vo::in_neighbour_region(2.1f, 0.1f, 5.0f, 0.5f, 0.5f, 2.0f));
}

TEST(Neighbour, NeverUnsafeOnNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(cfik::vo::in_neighbour_region(nan, 0.1, 5.0, 0.0, 0.0, 2.0));
  EXPECT_TRUE(cfik::vo::in_neighbour_region(10.0, nan, 5.0, 0.0, 0.0, 2.0));
  EXPECT_TRUE(cfik::vo::in_neighbour_region(10.0, 0.1, 5.0, nan, 0.0, 2.0));
  EXPECT_TRUE(cfik::vo::in_neighbour_region(10.0, 0.1, 5.0, 0.0, 0.0, nan));
}

TEST(Neighbour, NothingOutsideTheRegionCanCollideWithinTau) {
  // Property, checked against its definition: for random pairs outside the region and velocities
  // within the speed bounds, the two spheres moving in straight lines never touch within tau:
  // min over t in [0, tau] of ||c + t w|| > r_m + r_A, with c = p_A - p_m and w = v_A - v_m (closed
  // form: the square is a quadratic in t, minimised at -c.w / w.w clamped into [0, tau]). Worst
  // case head-on at both bounds, plus random directions at random speeds up to the bounds. psi
  // of the head-on case as well (psi < 0 is the solver's reading of the same property).
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  auto unit = [&]() {
    Eigen::Vector3d u;
    do u = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    while (u.squaredNorm() < 1e-6 || u.squaredNorm() > 1.0);
    return Eigen::Vector3d(u.normalized());
  };
  auto min_distance = [](const Eigen::Vector3d& c, const Eigen::Vector3d& w, double tau) {
    const double ww = w.squaredNorm();
    const double t = ww > 0.0 ? std::clamp(-c.dot(w) / ww, 0.0, tau) : 0.0;
    return (c + t * w).norm();
  };
  int outside = 0;
  double closest_slack_m = std::numeric_limits<double>::infinity();  // smallest distance - (r_m + r_A)
  for (int i = 0; i < cfik_test::kSignCases; ++i) {
    const double r_m = uniform(0.02, 0.2), r_A = uniform(0.02, 0.3), tau = uniform(0.1, 3.0);
    const double speed_A = uniform(0.0, 3.0), vmax = uniform(0.0, 2.0), gap = uniform(0.0, 8.0);
    if (cfik::vo::in_neighbour_region(gap, r_m, 5.0, speed_A, vmax, tau)) continue;
    ++outside;
    const Eigen::Vector3d c = unit() * (gap + r_m + r_A);  // p_A - p_m
    const Eigen::Vector3d c_hat = c.normalized();
    // Head-on: A at speed_A towards m, m at vmax towards A.
    const Eigen::Vector3d v_A_head = -speed_A * c_hat, v_m_head = vmax * c_hat;
    double d = min_distance(c, v_A_head - v_m_head, tau);
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector3d v_A = unit() * uniform(0.0, speed_A), v_m = unit() * uniform(0.0, vmax);
      d = std::min(d, min_distance(c, v_A - v_m, tau));
    }
    ASSERT_GT(d, r_m + r_A) << i << ": gap " << gap << " speeds " << speed_A << " + " << vmax << " tau " << tau;
    closest_slack_m = std::min(closest_slack_m, d - (r_m + r_A));
    ASSERT_LT(cfik::vo::sphere_sphere<double>(c, r_m + r_A, v_m_head - v_A_head, tau).value, 0.0) << i;
  }
  EXPECT_GT(outside, cfik_test::kSignCases / 10);
  std::printf("[ info     ] %d pairs outside the region; closest approach %.3g m beyond contact\n", outside,
              closest_slack_m);
}

}  // namespace
