// The speed-aware neighbour region (cfik/vo/neighbour.hpp).
#include <gtest/gtest.h>

#include <cmath>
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
  // Property: for random pairs outside the region (and every velocity within the speed bounds),
  // psi < 0. Worst case velocity: straight at each other at the bound.
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int outside = 0;
  for (int i = 0; i < cfik_test::kSignCases; ++i) {
    const double r_m = uniform(0.02, 0.2), r_A = uniform(0.02, 0.3), tau = uniform(0.1, 3.0);
    const double speed_A = uniform(0.0, 3.0), vmax = uniform(0.0, 2.0), gap = uniform(0.0, 8.0);
    if (cfik::vo::in_neighbour_region(gap, r_m, 5.0, speed_A, vmax, tau)) continue;
    ++outside;
    const Eigen::Vector3d c(gap + r_m + r_A, 0.0, 0.0);
    const Eigen::Vector3d v_rel(vmax + speed_A, 0.0, 0.0);
    ASSERT_LT(cfik::vo::sphere_sphere<double>(c, r_m + r_A, v_rel, tau).value, 0.0) << i;
  }
  EXPECT_GT(outside, cfik_test::kSignCases / 10);
}

}  // namespace
