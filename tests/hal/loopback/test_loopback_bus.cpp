// LoopbackBus: one-cycle delay, first-order lag, offsets and injected faults, no allocation.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "cfik_hal/loopback/loopback_bus.hpp"

namespace cfik::hal {
namespace {

constexpr std::size_t kN = 4;
constexpr std::uint32_t kPeriodUs = 10000;  // 100 Hz
constexpr double kDt = 0.01;

BusConfig config() {
  BusConfig c;
  c.joint_count = kN;
  c.cycle_period_us = kPeriodUs;
  for (std::size_t i = 0; i < kN; ++i) c.initial_position_rad[i] = 0.1 * static_cast<double>(i);
  return c;
}

class LoopbackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(bus.configure(config()), Result::ok);
    ASSERT_EQ(bus.activate(), Result::ok);
  }
  Result read() { return bus.read(now_us += kPeriodUs, states, kN); }
  Result write() { return bus.write(now_us, commands, kN); }

  LoopbackBus bus;
  std::uint64_t now_us = 0;
  JointState states[kN];
  JointCommand commands[kN];
};

TEST(LoopbackLifecycle, InactiveBusReportsInitialPositionsAndRefusesCommands) {
  LoopbackBus bus;
  ASSERT_EQ(bus.configure(config()), Result::ok);
  JointState s[kN];
  ASSERT_EQ(bus.read(0, s, kN), Result::ok);
  for (std::size_t i = 0; i < kN; ++i) {
    EXPECT_DOUBLE_EQ(s[i].position_rad, 0.1 * static_cast<double>(i));
    EXPECT_EQ(s[i].velocity_rad_s, 0.0);
    EXPECT_EQ(s[i].health, JointHealth::ok);
  }
  JointCommand c[kN];
  EXPECT_EQ(bus.write(0, c, kN), Result::error);
}

TEST_F(LoopbackTest, CommandBecomesStateAfterOneCycle) {
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(read(), Result::ok);
    if (k > 0) {
      for (std::size_t i = 0; i < kN; ++i) {
        EXPECT_EQ(states[i].position_rad, commands[i].position_rad) << "cycle " << k;
      }
    }
    for (std::size_t i = 0; i < kN; ++i) {
      commands[i].position_rad = 0.5 * k - 0.3 * static_cast<double>(i);
    }
    ASSERT_EQ(write(), Result::ok);
  }
  // A second read in the same cycle changes nothing without a new command.
  ASSERT_EQ(read(), Result::ok);
  const double p0 = states[0].position_rad;
  ASSERT_EQ(read(), Result::ok);
  EXPECT_EQ(states[0].position_rad, p0);
  EXPECT_EQ(states[0].velocity_rad_s, 0.0);
}

TEST_F(LoopbackTest, VelocityIsTheStepOverThePeriod) {
  ASSERT_EQ(read(), Result::ok);
  commands[0].position_rad = 0.02;
  commands[1].position_rad = 0.1;
  commands[2].position_rad = 0.2;
  commands[3].position_rad = 0.3;
  ASSERT_EQ(write(), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  EXPECT_NEAR(states[0].velocity_rad_s, 0.02 / kDt, 1e-12);
  EXPECT_NEAR(states[1].velocity_rad_s, 0.0, 1e-12);
}

TEST_F(LoopbackTest, NonFiniteCommandIsRejectedAndNothingMoves) {
  ASSERT_EQ(read(), Result::ok);
  commands[0].position_rad = 1.0;
  commands[3].position_rad = std::nan("");
  EXPECT_EQ(write(), Result::error);
  ASSERT_EQ(read(), Result::ok);
  EXPECT_EQ(states[0].position_rad, 0.0);
}

// Finite but huge: +1.7e308 then -1.7e308 made the position -1.7e308 and the velocity -inf,
// reported with health ok. Beyond kMaxPositionRad a command is refused and nothing moves.
TEST_F(LoopbackTest, HugeCommandIsRejectedAndEveryStateStaysFinite) {
  ASSERT_EQ(read(), Result::ok);
  commands[0].position_rad = 0.5;
  commands[2].position_rad = LoopbackBus::kMaxPositionRad * 1.0000001;
  EXPECT_EQ(write(), Result::error);
  commands[2].position_rad = -1.7e308;
  EXPECT_EQ(write(), Result::error);
  ASSERT_EQ(read(), Result::ok);
  EXPECT_EQ(states[0].position_rad, 0.0) << "a refused write moved another joint";
  commands[2].position_rad = -LoopbackBus::kMaxPositionRad;
  ASSERT_EQ(write(), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  for (std::size_t i = 0; i < kN; ++i) {
    EXPECT_TRUE(std::isfinite(states[i].position_rad)) << i;
    EXPECT_TRUE(std::isfinite(states[i].velocity_rad_s)) << i;
  }
  EXPECT_EQ(bus.set_position_offset(1, 2e6), Result::error);
  EXPECT_EQ(bus.set_position_offset(1, std::nan("")), Result::error);
  EXPECT_EQ(bus.set_position_offset(1, -1e6), Result::ok);
  BusConfig far = config();
  far.initial_position_rad[1] = 1e300;
  LoopbackBus other;
  EXPECT_EQ(other.configure(far), Result::error);
}

TEST(LoopbackLag, FirstOrderStepResponse) {
  LoopbackBus bus;
  constexpr double kTau = 0.05;
  ASSERT_EQ(bus.set_lag_time_constant(kTau), Result::ok);
  BusConfig c = config();
  ASSERT_EQ(bus.configure(c), Result::ok);
  ASSERT_EQ(bus.activate(), Result::ok);
  JointState s[kN];
  JointCommand cmd[kN];
  for (std::size_t i = 0; i < kN; ++i) cmd[i].position_rad = c.initial_position_rad[i] + 1.0;
  ASSERT_EQ(bus.write(0, cmd, kN), Result::ok);
  for (int k = 1; k <= 40; ++k) {
    ASSERT_EQ(bus.read(0, s, kN), Result::ok);
    ASSERT_EQ(bus.write(0, cmd, kN), Result::ok);
    const double expected = 1.0 - std::exp(-k * kDt / kTau);
    for (std::size_t i = 0; i < kN; ++i) {
      EXPECT_NEAR(s[i].position_rad - c.initial_position_rad[i], expected, 1e-12) << k;
    }
  }
  EXPECT_GT(s[0].position_rad - c.initial_position_rad[0], 0.999);
}

TEST(LoopbackLag, InvalidTimeConstantIsRejected) {
  LoopbackBus bus;
  EXPECT_EQ(bus.set_lag_time_constant(-0.1), Result::error);
  EXPECT_EQ(bus.set_lag_time_constant(std::nan("")), Result::error);
  EXPECT_EQ(bus.set_lag_time_constant(INFINITY), Result::error);
  EXPECT_EQ(bus.set_lag_time_constant(0.0), Result::ok);
}

TEST_F(LoopbackTest, LagChangeTakesEffectWhileActive) {
  ASSERT_EQ(bus.set_lag_time_constant(1.0), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  commands[0].position_rad = 1.0;
  ASSERT_EQ(write(), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  EXPECT_NEAR(states[0].position_rad, 1.0 - std::exp(-kDt / 1.0), 1e-12);
}

TEST_F(LoopbackTest, OffsetShiftsReportedButNotActualPosition) {
  ASSERT_EQ(bus.set_position_offset(1, 0.25), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  EXPECT_DOUBLE_EQ(states[1].position_rad, 0.1 + 0.25);
  EXPECT_DOUBLE_EQ(bus.actual_position_rad(1), 0.1);
  EXPECT_EQ(states[1].velocity_rad_s, 0.0);
  EXPECT_EQ(states[1].health, JointHealth::ok);
  EXPECT_EQ(bus.set_position_offset(kN, 0.1), Result::error);
  EXPECT_EQ(bus.set_position_offset(0, std::nan("")), Result::error);
}

TEST_F(LoopbackTest, InjectedFaultNamesTheJointAndHoldsIt) {
  ASSERT_EQ(read(), Result::ok);
  ASSERT_EQ(bus.inject_fault(2, JointHealth::drive_fault, 0x2310), Result::ok);
  for (std::size_t i = 0; i < kN; ++i) commands[i].position_rad = 1.0;
  ASSERT_EQ(write(), Result::ok);
  ASSERT_EQ(read(), Result::error);
  EXPECT_EQ(states[2].health, JointHealth::drive_fault);
  EXPECT_EQ(states[2].fault_code, 0x2310);
  EXPECT_DOUBLE_EQ(states[2].position_rad, 0.2) << "a faulted joint does not move";
  for (std::size_t i : {0u, 1u, 3u}) {
    EXPECT_EQ(states[i].health, JointHealth::ok);
    EXPECT_EQ(states[i].fault_code, 0);
    EXPECT_EQ(states[i].position_rad, 1.0);
  }
  // A transient code gives retry instead of error.
  ASSERT_EQ(bus.inject_fault(2, JointHealth::stale), Result::ok);
  EXPECT_EQ(read(), Result::retry);
  // Cleared: ok again, resumes from where it stands, follows the next command.
  ASSERT_EQ(bus.clear_fault(2), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  EXPECT_DOUBLE_EQ(states[2].position_rad, 0.2) << "no jump to the command sent while faulted";
  EXPECT_EQ(states[2].fault_code, 0);
  ASSERT_EQ(write(), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  EXPECT_EQ(states[2].position_rad, 1.0);
  EXPECT_EQ(bus.inject_fault(kN, JointHealth::timeout), Result::error);
}

TEST_F(LoopbackTest, DeactivateHoldsWhereTheJointsAre) {
  ASSERT_EQ(bus.set_lag_time_constant(0.1), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  commands[0].position_rad = 2.0;
  ASSERT_EQ(write(), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  const double p = states[0].position_rad;
  ASSERT_EQ(bus.deactivate(), Result::ok);
  for (int k = 0; k < 5; ++k) ASSERT_EQ(read(), Result::ok);
  EXPECT_EQ(states[0].position_rad, p);
  // Reactivation does not resume the old command either.
  ASSERT_EQ(bus.activate(), Result::ok);
  ASSERT_EQ(read(), Result::ok);
  EXPECT_EQ(states[0].position_rad, p);
}

TEST_F(LoopbackTest, CleanupAndReconfigureStartFresh) {
  ASSERT_EQ(bus.inject_fault(0, JointHealth::timeout), Result::ok);
  ASSERT_EQ(bus.set_position_offset(1, 1.0), Result::ok);
  ASSERT_EQ(bus.deactivate(), Result::ok);
  ASSERT_EQ(bus.cleanup(), Result::ok);
  EXPECT_EQ(bus.read(0, states, kN), Result::error);
  ASSERT_EQ(bus.configure(config()), Result::ok);
  ASSERT_EQ(bus.read(0, states, kN), Result::ok);
  EXPECT_EQ(states[0].health, JointHealth::ok);
  EXPECT_DOUBLE_EQ(states[1].position_rad, 0.1);
}

TEST_F(LoopbackTest, ReadAndWriteDoNotAllocate) {
  ASSERT_EQ(bus.set_lag_time_constant(0.02), Result::ok);
  JointBus& generic = bus;  // through the interface, as the control loop uses it
  const std::size_t n = test::allocations_during([&] {
    for (int k = 0; k < 1000; ++k) {
      (void)generic.read(static_cast<std::uint64_t>(k) * kPeriodUs, states, kN);
      for (std::size_t i = 0; i < kN; ++i) commands[i].position_rad = std::sin(0.01 * k);
      (void)generic.write(static_cast<std::uint64_t>(k) * kPeriodUs, commands, kN);
      if (k == 500) (void)bus.inject_fault(1, JointHealth::drive_fault, 1);
    }
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(test::counter_sees_allocations()) << "the count above proves nothing";
  EXPECT_EQ(bus.cycles(), 1000u);
  EXPECT_EQ(bus.writes(), 1000u);
}

}  // namespace
}  // namespace cfik::hal
