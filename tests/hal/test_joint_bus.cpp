// The lifecycle and argument checks JointBus enforces for every backend, seen through a
// recording fake backend; plus the fixed meanings of Result and JointHealth.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cfik_hal/joint_bus.hpp"

namespace cfik::hal {
namespace {

class FakeBus final : public JointBus {
 public:
  Result configure_result = Result::ok;
  Result activate_result = Result::ok;
  Result read_result = Result::ok;
  Result deactivate_result = Result::ok;
  Result cleanup_result = Result::ok;
  JointHealth health[kMaxJoints] = {};
  int configures = 0, activates = 0, reads = 0, writes = 0, deactivates = 0, cleanups = 0;

 protected:
  Result on_configure(const BusConfig&) override { ++configures; return configure_result; }
  Result on_activate() override { ++activates; return activate_result; }
  Result on_read(std::uint64_t, JointState* states) override {
    ++reads;
    for (std::size_t i = 0; i < joint_count(); ++i) states[i].health = health[i];
    return read_result;
  }
  Result on_write(std::uint64_t, const JointCommand*) override { ++writes; return Result::ok; }
  Result on_deactivate() override { ++deactivates; return deactivate_result; }
  Result on_cleanup() override { ++cleanups; return cleanup_result; }
};

BusConfig config(std::size_t n) {
  BusConfig c;
  c.joint_count = n;
  c.cycle_period_us = 1000;
  return c;
}

TEST(ResultMeaning, SeverityOfEveryHealthCode) {
  EXPECT_EQ(result_for(JointHealth::ok), Result::ok);
  EXPECT_EQ(result_for(JointHealth::not_enabled), Result::retry);
  EXPECT_EQ(result_for(JointHealth::stale), Result::retry);
  EXPECT_EQ(result_for(JointHealth::protocol_error), Result::retry);
  EXPECT_EQ(result_for(JointHealth::timeout), Result::error);
  EXPECT_EQ(result_for(JointHealth::drive_fault), Result::error);
  EXPECT_EQ(result_for(JointHealth::bus_error), Result::error);
}

TEST(ResultMeaning, WorstOrdersErrorAboveRetryAboveOk) {
  const Result all[] = {Result::ok, Result::retry, Result::error};
  for (Result a : all) {
    for (Result b : all) {
      const Result w = worst(a, b);
      EXPECT_TRUE(w == a || w == b);
      EXPECT_GE(static_cast<int>(w), static_cast<int>(a));
      EXPECT_GE(static_cast<int>(w), static_cast<int>(b));
    }
  }
  EXPECT_STREQ(to_string(Result::retry), "retry");
  EXPECT_STREQ(to_string(JointHealth::drive_fault), "drive_fault");
  EXPECT_STREQ(to_string(LifecycleState::inactive), "inactive");
}

TEST(JointBusLifecycle, ConfigValidation) {
  FakeBus bus;
  EXPECT_EQ(bus.configure(config(0)), Result::error);
  EXPECT_EQ(bus.configure(config(kMaxJoints + 1)), Result::error);
  BusConfig no_period = config(3);
  no_period.cycle_period_us = 0;
  EXPECT_EQ(bus.configure(no_period), Result::error);
  BusConfig nan_start = config(3);
  nan_start.initial_position_rad[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(bus.configure(nan_start), Result::error);
  EXPECT_EQ(bus.configures, 0) << "the backend never sees an invalid config";
  EXPECT_EQ(bus.state(), LifecycleState::unconfigured);
  EXPECT_EQ(bus.joint_count(), 0u);
  EXPECT_EQ(bus.configure(config(kMaxJoints)), Result::ok);
  EXPECT_EQ(bus.joint_count(), kMaxJoints);
}

TEST(JointBusLifecycle, EachStateAllowsOnlyItsCalls) {
  FakeBus bus;
  JointState s[2];
  JointCommand c[2];
  // unconfigured: only configure.
  EXPECT_EQ(bus.read(0, s, 2), Result::error);
  EXPECT_EQ(bus.write(0, c, 2), Result::error);
  EXPECT_EQ(bus.activate(), Result::error);
  EXPECT_EQ(bus.deactivate(), Result::error);
  EXPECT_EQ(bus.cleanup(), Result::error);
  ASSERT_EQ(bus.configure(config(2)), Result::ok);
  // inactive: states may be read, commands not.
  EXPECT_EQ(bus.state(), LifecycleState::inactive);
  EXPECT_EQ(bus.configure(config(2)), Result::error);
  EXPECT_EQ(bus.read(0, s, 2), Result::ok);
  EXPECT_EQ(bus.write(0, c, 2), Result::error);
  EXPECT_EQ(bus.deactivate(), Result::error);
  ASSERT_EQ(bus.activate(), Result::ok);
  // active: read, write, deactivate.
  EXPECT_EQ(bus.state(), LifecycleState::active);
  EXPECT_EQ(bus.activate(), Result::error);
  EXPECT_EQ(bus.cleanup(), Result::error);
  EXPECT_EQ(bus.read(0, s, 2), Result::ok);
  EXPECT_EQ(bus.write(0, c, 2), Result::ok);
  ASSERT_EQ(bus.deactivate(), Result::ok);
  EXPECT_EQ(bus.write(0, c, 2), Result::error);
  ASSERT_EQ(bus.cleanup(), Result::ok);
  EXPECT_EQ(bus.state(), LifecycleState::unconfigured);
  EXPECT_EQ(bus.reads, 2);
  EXPECT_EQ(bus.writes, 1);
}

TEST(JointBusLifecycle, FailedTransitionsKeepTheState) {
  FakeBus bus;
  bus.configure_result = Result::retry;
  EXPECT_EQ(bus.configure(config(1)), Result::retry);
  EXPECT_EQ(bus.state(), LifecycleState::unconfigured);
  bus.configure_result = Result::ok;
  ASSERT_EQ(bus.configure(config(1)), Result::ok);
  bus.activate_result = Result::error;
  EXPECT_EQ(bus.activate(), Result::error);
  EXPECT_EQ(bus.state(), LifecycleState::inactive);
  bus.activate_result = Result::ok;
  ASSERT_EQ(bus.activate(), Result::ok);
  // deactivate and cleanup always complete: the backend's result is only reported.
  bus.deactivate_result = Result::error;
  EXPECT_EQ(bus.deactivate(), Result::error);
  EXPECT_EQ(bus.state(), LifecycleState::inactive);
  bus.cleanup_result = Result::error;
  EXPECT_EQ(bus.cleanup(), Result::error);
  EXPECT_EQ(bus.state(), LifecycleState::unconfigured);
}

TEST(JointBusArguments, CountNullAndNonFiniteAreRejectedBeforeTheBackend) {
  FakeBus bus;
  ASSERT_EQ(bus.configure(config(3)), Result::ok);
  ASSERT_EQ(bus.activate(), Result::ok);
  JointState s[4];
  JointCommand c[4];
  EXPECT_EQ(bus.read(0, s, 2), Result::error);
  EXPECT_EQ(bus.read(0, s, 4), Result::error);
  EXPECT_EQ(bus.read(0, nullptr, 3), Result::error);
  EXPECT_EQ(bus.write(0, c, 2), Result::error);
  EXPECT_EQ(bus.write(0, nullptr, 3), Result::error);
  c[1].position_rad = std::numeric_limits<double>::infinity();
  EXPECT_EQ(bus.write(0, c, 3), Result::error);
  c[1].position_rad = std::nan("");
  EXPECT_EQ(bus.write(0, c, 3), Result::error);
  EXPECT_EQ(bus.reads, 0);
  EXPECT_EQ(bus.writes, 0);
}

TEST(JointBusRead, ResultIsTheWorstOverJointsAndBackend) {
  FakeBus bus;
  ASSERT_EQ(bus.configure(config(3)), Result::ok);
  JointState s[3];
  EXPECT_EQ(bus.read(0, s, 3), Result::ok);
  bus.health[1] = JointHealth::stale;
  EXPECT_EQ(bus.read(0, s, 3), Result::retry);
  bus.health[2] = JointHealth::timeout;
  EXPECT_EQ(bus.read(0, s, 3), Result::error);
  EXPECT_EQ(s[2].health, JointHealth::timeout) << "the caller can tell which joint and what";
  bus.health[1] = bus.health[2] = JointHealth::ok;
  bus.read_result = Result::retry;
  EXPECT_EQ(bus.read(0, s, 3), Result::retry);
}

}  // namespace
}  // namespace cfik::hal
