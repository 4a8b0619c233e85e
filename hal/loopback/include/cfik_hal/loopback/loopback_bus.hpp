// cfik::hal::LoopbackBus: the simulated joint bus (ros2_control's mock hardware).
//
// Commands become states after one cycle: each read() advances every joint by one cycle
// period toward the last written command, so the command written in cycle k is what read()
// returns in cycle k+1. Optional first-order lag (time constant tau, discretised with the
// configured period: x += (1 - exp(-dt / tau)) * (target - x); tau = 0 is the exact one-cycle
// delay). Fault injection: a per-joint position offset (the reported position is the actual
// one plus the offset) and a per-joint injected health code (the joint reports it and stops
// following commands until cleared). Positions, commands and offsets are bounded by
// kMaxPositionRad, so every reported state is finite: a command or offset beyond it is refused
// (error, nothing changes), as a drive refuses a target outside its range. No OS calls, no heap.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cfik_hal/joint_bus.hpp"

namespace cfik::hal {

class LoopbackBus final : public JointBus {
 public:
  /// The largest |position|, |command| or |offset| the simulated joints take (rad): far beyond
  /// any joint's range, small enough that position + offset and the velocity stay finite.
  static constexpr double kMaxPositionRad = 1e6;

  LoopbackBus() = default;

  /// Sets the first-order lag time constant in seconds (0 = none, the default); finite and
  /// >= 0, otherwise error and no change. May be called in any state. Real-time safe: yes.
  Result set_lag_time_constant(double tau_s) noexcept;

  /// Sets joint's reported-position offset in rad (fault injection; 0 = none). Needs a
  /// configured bus, a valid joint and |offset_rad| <= kMaxPositionRad, otherwise error.
  /// Real-time safe: yes.
  Result set_position_offset(std::size_t joint, double offset_rad) noexcept;

  /// Makes joint report `health` (and fault_code) from the next read() on; while its health
  /// is not ok the joint holds still and ignores commands. Injecting JointHealth::ok clears.
  /// Needs a configured bus and a valid joint, otherwise error. Real-time safe: yes.
  Result inject_fault(std::size_t joint, JointHealth health, std::uint16_t fault_code = 0) noexcept;

  /// Clears an injected fault: the joint reports ok and follows commands again from where it
  /// stands (no jump to an old command). Real-time safe: yes.
  Result clear_fault(std::size_t joint) noexcept { return inject_fault(joint, JointHealth::ok); }

  /// The true simulated position without the injected offset (0 for an invalid joint), for
  /// ground-truth checks such as clearance. Real-time safe: yes.
  double actual_position_rad(std::size_t joint) const noexcept;

  /// Number of read() calls (simulation steps) since configure(). Real-time safe: yes.
  std::uint64_t cycles() const noexcept { return cycles_; }

  /// Number of write() calls that reached the backend (a state or argument check refusing one
  /// first does not count) since configure(), refused commands included: what a test checks
  /// to prove that nothing was written. Real-time safe: yes.
  std::uint64_t writes() const noexcept { return writes_; }

 protected:
  Result on_configure(const BusConfig& config) override;
  Result on_activate() override;
  Result on_read(std::uint64_t now_us, JointState* states) override;
  Result on_write(std::uint64_t now_us, const JointCommand* commands) override;
  Result on_deactivate() override;
  Result on_cleanup() override;

 private:
  void update_gain() noexcept;
  void hold_all() noexcept;

  std::size_t n_ = 0;
  double dt_s_ = 0.0;
  double tau_s_ = 0.0;
  double gain_ = 1.0;  // fraction of the remaining error removed per cycle
  std::uint64_t cycles_ = 0;
  std::uint64_t writes_ = 0;
  double position_[kMaxJoints] = {};
  double target_[kMaxJoints] = {};
  double offset_[kMaxJoints] = {};
  JointHealth health_[kMaxJoints] = {};
  std::uint16_t fault_code_[kMaxJoints] = {};
};

}  // namespace cfik::hal
