// cfik::hal::MonotonicClock: the POSIX backend of hal::Clock. CLOCK_MONOTONIC, absolute-time
// sleeps (clock_nanosleep with TIMER_ABSTIME, so a fixed-rate loop does not drift by the
// wake-up latency of each cycle). One of the two places in hal that touch the OS (with
// SocketCAN); firmware sees only hal::Clock.
#pragma once

#include <cerrno>
#include <cstdint>
#include <ctime>

#include "cfik_hal/clock.hpp"

namespace cfik::hal {

class MonotonicClock final : public Clock {
 public:
  /// Real-time safe: yes (vDSO clock_gettime).
  std::uint64_t now_us() noexcept override {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
  }
  /// Sleeps until CLOCK_MONOTONIC reaches deadline_us (returns at once if it has). Real-time
  /// safe: yes (a blocking system call with a deadline, no allocation).
  void sleep_until_us(std::uint64_t deadline_us) noexcept override {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline_us / 1000000u);
    ts.tv_nsec = static_cast<long>((deadline_us % 1000000u) * 1000u);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
};

}  // namespace cfik::hal
