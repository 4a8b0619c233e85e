// The stopwatch of the cell's control loops: CLOCK_MONOTONIC via std::chrono::steady_clock.
// Tools may touch the OS; firmware sees only the hal::Clock interface.
#pragma once

#include <chrono>
#include <thread>

#include "cfik_hal/clock.hpp"

namespace cfik::cell {

class SteadyClock final : public hal::Clock {
 public:
  std::uint64_t now_us() noexcept override {
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
  }
  void sleep_until_us(std::uint64_t deadline_us) noexcept override {
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::microseconds(deadline_us)));
  }
};

}  // namespace cfik::cell
