// The cell's per-joint limit check (the report's "limit violations"): the true motion and the
// command, each against the limits and v_max dt. Hand-made cases on a joint with limits
// [-1, 2] rad and v_max 2 rad/s at dt 0.01 s (v_max dt = 0.02 rad).
#include <gtest/gtest.h>

#include <limits>

#include "cfik_cell/limit_check.hpp"

namespace {

using cfik::cell::JointBounds;
using cfik::cell::JointCycle;
using cfik::cell::violates_limits;

constexpr double kDt = 0.01;
const JointBounds kJoint{-1.0, 2.0, 2.0, 0.0};

bool bad(double q, double q_prev, double q_cmd, bool hold = false, const JointBounds& b = kJoint) {
  return violates_limits(JointCycle{q, q_prev, q_cmd, hold}, b, kDt);
}

}  // namespace

TEST(LimitCheck, MotionAndCommandWithinTheLimitsPass) {
  EXPECT_FALSE(bad(0.5, 0.49, 0.51));
  EXPECT_FALSE(bad(0.5, 0.48, 0.52));   // exactly v_max dt, both ways
  EXPECT_FALSE(bad(2.0, 1.99, 2.0));    // at the upper limit
  EXPECT_FALSE(bad(-1.0, -0.99, -1.0)); // at the lower limit
}

TEST(LimitCheck, TrueMotionBeyondALimitOrTooFast) {
  EXPECT_TRUE(bad(2.001, 1.99, 2.0));
  EXPECT_TRUE(bad(-1.001, -0.99, -1.0));
  EXPECT_TRUE(bad(0.5, 0.47, 0.5));  // moved 0.03 > 0.02
}

// With a lag the joint follows a tenth of the command: only the command shows the fault.
TEST(LimitCheck, ACommandBeyondALimitOrVmaxDtFromTheJoint) {
  EXPECT_TRUE(bad(1.995, 1.99, 2.05));  // commanded past the upper limit
  EXPECT_TRUE(bad(0.5, 0.499, 0.75));   // commanded 0.25 rad away in one cycle
  EXPECT_TRUE(bad(0.5, 0.499, 0.25));
  // A hold re-sends an older command: the limits bound it, v_max dt does not.
  EXPECT_FALSE(bad(0.5, 0.499, 0.55, true));
  EXPECT_TRUE(bad(0.5, 0.499, 2.05, true));
}

TEST(LimitCheck, AQuantisedReadingAllowsOneCount) {
  const JointBounds quantised{-1.0, 2.0, 2.0, 1e-3};
  EXPECT_FALSE(bad(2.0004, 1.99, 2.0, false, quantised));  // half a count past the limit
  EXPECT_TRUE(bad(2.0006, 1.99, 2.0, false, quantised));
  EXPECT_FALSE(bad(0.5, 0.479, 0.5, false, quantised));    // v_max dt + one count
  EXPECT_TRUE(bad(0.5, 0.4785, 0.5, false, quantised));
}

TEST(LimitCheck, NanIsAViolation) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(bad(nan, 0.5, 0.5));
  EXPECT_TRUE(bad(0.5, nan, 0.5));
  EXPECT_TRUE(bad(0.5, 0.5, nan));
  EXPECT_TRUE(bad(0.5, 0.5, nan, true));
}
