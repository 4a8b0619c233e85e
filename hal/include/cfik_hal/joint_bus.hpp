// cfik::hal::JointBus: the OS-free interface between the fixed-rate control loop and the joints.
//
// The lifecycle is the API (ros2_control words): configure -> activate -> {read, write}* ->
// deactivate -> cleanup. This class enforces the lifecycle and the argument checks once for
// every backend; a backend implements the protected on_*() hooks and sees only valid calls.
//
// A cycle of the loop is: read(now, states, n); compute; write(now, commands, n).
// Everything is sized at configure() (at most kMaxJoints); read() and write() do not
// allocate, do not look anything up by key, and never throw.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "cfik_hal/interface_delete.hpp"
#include "cfik_hal/joint_types.hpp"

namespace cfik::hal {

class JointBus {
 public:
  JointBus() = default;
  JointBus(const JointBus&) = delete;
  JointBus& operator=(const JointBus&) = delete;
  virtual ~JointBus() = default;
  /// Deletion through the interface: the global heap on hosted builds, a trap on heap-free ones
  /// (cfik_hal/interface_delete.hpp says why). Real-time safe: no.
  static void operator delete(void* p, std::size_t size) noexcept { detail::interface_delete(p, size); }

  /// unconfigured -> inactive. Validates the config (1..kMaxJoints joints, period > 0,
  /// finite initial positions) and sizes every buffer. On anything but ok the bus stays
  /// unconfigured. Real-time safe: no.
  Result configure(const BusConfig& config) {
    if (state_ != LifecycleState::unconfigured || !valid(config)) return Result::error;
    const Result r = on_configure(config);
    if (r == Result::ok) {
      config_ = config;
      state_ = LifecycleState::inactive;
    }
    return r;
  }

  /// inactive -> active: commands are accepted from now on. A backend whose drives need
  /// several cycles to enable becomes active at once and reports JointHealth::not_enabled
  /// (read() returns retry) until they are ready; hold meanwhile. On anything but ok the bus
  /// stays inactive. Real-time safe: no.
  Result activate() {
    if (state_ != LifecycleState::inactive) return Result::error;
    const Result r = on_activate();
    if (r == Result::ok) state_ = LifecycleState::active;
    return r;
  }

  /// Fills states[0..count) with the joints' current states; count must equal joint_count().
  /// Allowed when inactive or active. Returns the worst of the backend's own result and
  /// result_for(health) over all joints; every entry is filled whatever the result, so the
  /// caller can see which joint failed and how. Real-time safe: yes.
  Result read(std::uint64_t now_us, JointState* states, std::size_t count) {
    if (state_ == LifecycleState::unconfigured || states == nullptr ||
        count != config_.joint_count) {
      return Result::error;
    }
    Result r = on_read(now_us, states);
    for (std::size_t i = 0; i < count; ++i) r = worst(r, result_for(states[i].health));
    return r;
  }

  /// Sends commands[0..count) to the joints; count must equal joint_count() and every
  /// position must be finite (otherwise nothing is sent and the result is error). Allowed
  /// only when active. Real-time safe: yes.
  Result write(std::uint64_t now_us, const JointCommand* commands, std::size_t count) {
    if (state_ != LifecycleState::active || commands == nullptr ||
        count != config_.joint_count) {
      return Result::error;
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (!std::isfinite(commands[i].position_rad)) return Result::error;
    }
    return on_write(now_us, commands);
  }

  /// active -> inactive: commands are no longer accepted and the joints hold where they are.
  /// The bus becomes inactive whatever the backend reports. Real-time safe: no.
  Result deactivate() {
    if (state_ != LifecycleState::active) return Result::error;
    const Result r = on_deactivate();
    state_ = LifecycleState::inactive;
    return r;
  }

  /// inactive -> unconfigured: releases what configure() set up. The bus becomes
  /// unconfigured whatever the backend reports. Real-time safe: no.
  Result cleanup() {
    if (state_ != LifecycleState::inactive) return Result::error;
    const Result r = on_cleanup();
    state_ = LifecycleState::unconfigured;
    config_ = BusConfig{};
    return r;
  }

  /// The current lifecycle state. Real-time safe: yes.
  LifecycleState state() const noexcept { return state_; }

  /// Joints served, 0 when unconfigured. Real-time safe: yes.
  std::size_t joint_count() const noexcept { return config_.joint_count; }

  /// The accepted configuration (default-constructed when unconfigured). Real-time safe: yes.
  const BusConfig& config() const noexcept { return config_; }

  /// Whether configure() would accept this config's generic part. Real-time safe: yes.
  static bool valid(const BusConfig& config) noexcept {
    if (config.joint_count == 0 || config.joint_count > kMaxJoints) return false;
    if (config.cycle_period_us == 0) return false;
    for (std::size_t i = 0; i < config.joint_count; ++i) {
      if (!std::isfinite(config.initial_position_rad[i])) return false;
    }
    return true;
  }

 protected:
  // Backend hooks. Called only in the allowed state with validated arguments; arrays have
  // exactly joint_count() entries. on_configure gets the validated config (joint_count() is
  // still 0 while it runs). on_read must fill every entry, whatever it returns.
  virtual Result on_configure(const BusConfig& config) = 0;
  virtual Result on_activate() = 0;
  virtual Result on_read(std::uint64_t now_us, JointState* states) = 0;
  virtual Result on_write(std::uint64_t now_us, const JointCommand* commands) = 0;
  virtual Result on_deactivate() = 0;
  virtual Result on_cleanup() = 0;

 private:
  LifecycleState state_ = LifecycleState::unconfigured;
  BusConfig config_{};
};

}  // namespace cfik::hal
