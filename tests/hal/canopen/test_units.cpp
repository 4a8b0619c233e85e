// counts <-> radians per joint: known values, rounding, round trips across the whole int32
// range (strided, plus every value near the ends and the offset), saturation instead of wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "cfik_hal/canopen/units.hpp"

namespace cfik::hal::canopen {
namespace {

constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();
constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
constexpr double kPi = 3.14159265358979323846;

JointScaling scaling(double cpr, int dir, std::int32_t zero) {
  JointScaling s;
  s.counts_per_rad = cpr;
  s.direction = static_cast<std::int8_t>(dir);
  s.zero_offset_counts = zero;
  return s;
}

// Scalings from coarse to very fine, both directions, offsets at the extremes.
const JointScaling kScalings[] = {
    scaling(1.0, 1, 0),
    scaling(2.0, -1, 0),
    scaling(524288.0 * 100.0 / (2.0 * kPi), 1, 123456789),  // 19-bit encoder, 100:1 gear
    scaling(4096.0 / (2.0 * kPi), -1, -77),
    scaling(1e7, 1, kMin),
    scaling(1e-2, -1, kMax),
    scaling(651898.6482, 1, kMax),
    scaling(3.3, -1, kMin),
};

std::vector<std::int32_t> sample_counts(std::int32_t zero) {
  std::vector<std::int32_t> v;
  for (std::int64_t c = kMin; c <= kMax; c += 65521) v.push_back(static_cast<std::int32_t>(c));
  for (std::int64_t centre : {std::int64_t{kMin}, std::int64_t{kMax}, std::int64_t{0}, std::int64_t{zero}}) {
    for (std::int64_t d = -2000; d <= 2000; ++d) {
      const std::int64_t c = centre + d;
      if (c >= kMin && c <= kMax) v.push_back(static_cast<std::int32_t>(c));
    }
  }
  return v;
}

TEST(Units, ValidScaling) {
  EXPECT_TRUE(valid_scaling(scaling(1.0, 1, 0)));
  EXPECT_TRUE(valid_scaling(scaling(1e-9, -1, kMin)));
  EXPECT_FALSE(valid_scaling(scaling(0.0, 1, 0)));
  EXPECT_FALSE(valid_scaling(scaling(-1.0, 1, 0)));
  EXPECT_FALSE(valid_scaling(scaling(std::nan(""), 1, 0)));
  EXPECT_FALSE(valid_scaling(scaling(INFINITY, 1, 0)));
  EXPECT_FALSE(valid_scaling(scaling(1.0, 0, 0)));
  EXPECT_FALSE(valid_scaling(scaling(1.0, 2, 0)));
}

TEST(Units, KnownValuesDirectionAndOffset) {
  std::int32_t c = 0;
  double r = 0;
  EXPECT_EQ(radians_to_counts(scaling(1000, 1, 0), 1.0, &c), UnitStatus::ok);
  EXPECT_EQ(c, 1000);
  EXPECT_EQ(radians_to_counts(scaling(1000, -1, 0), 1.0, &c), UnitStatus::ok);
  EXPECT_EQ(c, -1000);
  EXPECT_EQ(radians_to_counts(scaling(1000, 1, 500), 1.0, &c), UnitStatus::ok);
  EXPECT_EQ(c, 1500);
  EXPECT_EQ(radians_to_counts(scaling(1000, -1, 500), 1.0, &c), UnitStatus::ok);
  EXPECT_EQ(c, -500);
  EXPECT_EQ(counts_to_radians(scaling(1000, -1, 500), -500, &r), UnitStatus::ok);
  EXPECT_DOUBLE_EQ(r, 1.0);
  EXPECT_EQ(counts_to_radians(scaling(4096 / (2 * kPi), 1, 0), 4096, &r), UnitStatus::ok);
  EXPECT_NEAR(r, 2 * kPi, 1e-12);
}

TEST(Units, RoundsToNearestTiesAwayFromZero) {
  std::int32_t c = 0;
  const JointScaling s = scaling(2.0, 1, 0);
  ASSERT_EQ(radians_to_counts(s, 0.25, &c), UnitStatus::ok);
  EXPECT_EQ(c, 1);
  ASSERT_EQ(radians_to_counts(s, -0.25, &c), UnitStatus::ok);
  EXPECT_EQ(c, -1);
  ASSERT_EQ(radians_to_counts(s, 0.2, &c), UnitStatus::ok);
  EXPECT_EQ(c, 0);
  ASSERT_EQ(radians_to_counts(s, 0.3, &c), UnitStatus::ok);
  EXPECT_EQ(c, 1);
}

TEST(Units, RoundTripAcrossTheWholeInt32Range) {
  for (const JointScaling& s : kScalings) {
    for (std::int32_t counts : sample_counts(s.zero_offset_counts)) {
      double rad = 0.0;
      ASSERT_EQ(counts_to_radians(s, counts, &rad), UnitStatus::ok);
      ASSERT_TRUE(std::isfinite(rad));
      std::int32_t back = 0;
      ASSERT_EQ(radians_to_counts(s, rad, &back), UnitStatus::ok)
          << counts << " cpr " << s.counts_per_rad << " zero " << s.zero_offset_counts;
      ASSERT_EQ(back, counts) << "cpr " << s.counts_per_rad << " zero " << s.zero_offset_counts;
    }
  }
}

TEST(Units, CountDifferenceNeverWraps) {
  double r = 0.0;
  // zero at the top, counts at the bottom: 2^32 - 1 counts below zero, not +1 (wrapped).
  ASSERT_EQ(counts_to_radians(scaling(1.0, 1, kMax), kMin, &r), UnitStatus::ok);
  EXPECT_EQ(r, -4294967295.0);
  ASSERT_EQ(counts_to_radians(scaling(1.0, 1, kMin), kMax, &r), UnitStatus::ok);
  EXPECT_EQ(r, 4294967295.0);
  ASSERT_EQ(counts_to_radians(scaling(1.0, -1, kMin), kMax, &r), UnitStatus::ok);
  EXPECT_EQ(r, -4294967295.0);
  // and back: exactly representable, no saturation.
  std::int32_t c = 0;
  ASSERT_EQ(radians_to_counts(scaling(1.0, 1, kMax), -4294967295.0, &c), UnitStatus::ok);
  EXPECT_EQ(c, kMin);
}

TEST(Units, SaturatesAtTheInt32EndsInsteadOfWrapping) {
  std::int32_t c = 0;
  const JointScaling unit = scaling(1.0, 1, 0);
  EXPECT_EQ(radians_to_counts(unit, 2147483647.0, &c), UnitStatus::ok);
  EXPECT_EQ(c, kMax);
  EXPECT_EQ(radians_to_counts(unit, 2147483647.4, &c), UnitStatus::ok);
  EXPECT_EQ(c, kMax);
  EXPECT_EQ(radians_to_counts(unit, 2147483647.5, &c), UnitStatus::saturated);
  EXPECT_EQ(c, kMax);
  EXPECT_EQ(radians_to_counts(unit, 2147483648.0, &c), UnitStatus::saturated);
  EXPECT_EQ(c, kMax);
  EXPECT_EQ(radians_to_counts(unit, -2147483648.0, &c), UnitStatus::ok);
  EXPECT_EQ(c, kMin);
  EXPECT_EQ(radians_to_counts(unit, -2147483648.4, &c), UnitStatus::ok);
  EXPECT_EQ(c, kMin);
  EXPECT_EQ(radians_to_counts(unit, -2147483648.5, &c), UnitStatus::saturated);
  EXPECT_EQ(c, kMin);
  EXPECT_EQ(radians_to_counts(unit, std::numeric_limits<double>::max(), &c), UnitStatus::saturated);
  EXPECT_EQ(c, kMax);
  EXPECT_EQ(radians_to_counts(unit, -std::numeric_limits<double>::max(), &c), UnitStatus::saturated);
  EXPECT_EQ(c, kMin);
  // An offset near the end: one radian more saturates rather than wrapping to negative.
  EXPECT_EQ(radians_to_counts(scaling(1000.0, 1, kMax - 10), 1.0, &c), UnitStatus::saturated);
  EXPECT_EQ(c, kMax);
  EXPECT_EQ(radians_to_counts(scaling(1000.0, -1, kMin + 10), 1.0, &c), UnitStatus::saturated);
  EXPECT_EQ(c, kMin);
  // Overflow of rad * cpr itself (to infinity) still saturates.
  EXPECT_EQ(radians_to_counts(scaling(1e300, 1, 0), 1e300, &c), UnitStatus::saturated);
  EXPECT_EQ(c, kMax);
}

TEST(Units, MonotonicInRadians) {
  for (const JointScaling& s : kScalings) {
    std::int32_t prev = 0;
    bool first = true;
    const double span = 4.5e9 / s.counts_per_rad;  // beyond the int32 range both ways
    for (int i = -20000; i <= 20000; ++i) {
      std::int32_t c = 0;
      const UnitStatus st = radians_to_counts(s, span * i / 20000.0, &c);
      ASSERT_NE(st, UnitStatus::invalid);
      if (!first) {
        if (s.direction > 0) {
          ASSERT_GE(c, prev);
        } else {
          ASSERT_LE(c, prev);
        }
      }
      prev = c;
      first = false;
    }
  }
}

TEST(Units, InvalidInputsWriteNothing) {
  std::int32_t c = 1234;
  double r = 5.0;
  EXPECT_EQ(radians_to_counts(scaling(1, 1, 0), std::nan(""), &c), UnitStatus::invalid);
  EXPECT_EQ(radians_to_counts(scaling(1, 1, 0), INFINITY, &c), UnitStatus::invalid);
  EXPECT_EQ(radians_to_counts(scaling(0, 1, 0), 1.0, &c), UnitStatus::invalid);
  EXPECT_EQ(radians_to_counts(scaling(1, 1, 0), 1.0, nullptr), UnitStatus::invalid);
  EXPECT_EQ(c, 1234);
  EXPECT_EQ(counts_to_radians(scaling(1, 0, 0), 1, &r), UnitStatus::invalid);
  EXPECT_EQ(counts_to_radians(scaling(1, 1, 0), 1, nullptr), UnitStatus::invalid);
  EXPECT_EQ(r, 5.0);
}

TEST(Units, VelocityHasNoOffsetAndSaturates) {
  const JointScaling s = scaling(1000.0, -1, 999999);
  std::int32_t v = 0;
  double w = 0.0;
  ASSERT_EQ(rad_s_to_counts_per_s(s, 2.0, &v), UnitStatus::ok);
  EXPECT_EQ(v, -2000);
  ASSERT_EQ(counts_per_s_to_rad_s(s, -2000, &w), UnitStatus::ok);
  EXPECT_DOUBLE_EQ(w, 2.0);
  EXPECT_EQ(rad_s_to_counts_per_s(s, -1e9, &v), UnitStatus::saturated);
  EXPECT_EQ(v, kMax);
  ASSERT_EQ(counts_per_s_to_rad_s(s, kMin, &w), UnitStatus::ok);
  EXPECT_DOUBLE_EQ(w, 2147483648.0 / 1000.0);
  EXPECT_EQ(rad_s_to_counts_per_s(s, std::nan(""), &v), UnitStatus::invalid);
}

}  // namespace
}  // namespace cfik::hal::canopen
