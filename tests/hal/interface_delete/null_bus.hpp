// A JointBus backend that does nothing, for the interface_delete tests. `padding` gives it a size
// of its own, larger than JointBus.
#pragma once

#include "cfik_hal/joint_bus.hpp"

namespace cfik::hal::test {

class NullBus final : public JointBus {
 public:
  double padding[40] = {};

 protected:
  Result on_configure(const BusConfig&) override { return Result::ok; }
  Result on_activate() override { return Result::ok; }
  Result on_read(std::uint64_t, JointState*) override { return Result::ok; }
  Result on_write(std::uint64_t, const JointCommand*) override { return Result::ok; }
  Result on_deactivate() override { return Result::ok; }
  Result on_cleanup() override { return Result::ok; }
};

}  // namespace cfik::hal::test
