// cfik::hal::Clock: the control loop's only notion of time. OS-free interface; a POSIX backend
// (tools) sleeps on CLOCK_MONOTONIC with absolute deadlines, a simulated clock (tests, scenario
// runs) advances only when told to.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cfik_hal/interface_delete.hpp"

namespace cfik::hal {

class Clock {
 public:
  Clock() = default;
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;
  virtual ~Clock() = default;
  /// Deletion through the interface: the global heap on hosted builds, a trap on heap-free ones
  /// (cfik_hal/interface_delete.hpp says why). Real-time safe: no.
  static void operator delete(void* p, std::size_t size) noexcept { detail::interface_delete(p, size); }

  /// Monotonic time in microseconds. Real-time safe: yes.
  virtual std::uint64_t now_us() noexcept = 0;

  /// Blocks until now_us() >= deadline_us (returns at once when it already is). An absolute
  /// deadline, so a late cycle does not shift every later one. Real-time safe: yes.
  virtual void sleep_until_us(std::uint64_t deadline_us) noexcept = 0;
};

/// A clock that only moves when advanced: deterministic runs faster than real time.
class SimulatedClock final : public Clock {
 public:
  /// Real-time safe: yes.
  std::uint64_t now_us() noexcept override { return now_us_; }
  /// Jumps to the deadline (never backwards). Real-time safe: yes.
  void sleep_until_us(std::uint64_t deadline_us) noexcept override {
    if (deadline_us > now_us_) now_us_ = deadline_us;
  }
  /// Moves time forward by dt_us. Real-time safe: yes.
  void advance_us(std::uint64_t dt_us) noexcept { now_us_ += dt_us; }

 private:
  std::uint64_t now_us_ = 0;
};

}  // namespace cfik::hal
