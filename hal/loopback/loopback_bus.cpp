#include "cfik_hal/loopback/loopback_bus.hpp"

#include <cmath>

namespace cfik::hal {

Result LoopbackBus::set_lag_time_constant(double tau_s) noexcept {
  if (!std::isfinite(tau_s) || tau_s < 0.0) return Result::error;
  tau_s_ = tau_s;
  update_gain();
  return Result::ok;
}

Result LoopbackBus::set_position_offset(std::size_t joint, double offset_rad) noexcept {
  if (joint >= n_ || !(std::abs(offset_rad) <= kMaxPositionRad)) return Result::error;  // NaN too
  offset_[joint] = offset_rad;
  return Result::ok;
}

Result LoopbackBus::inject_fault(std::size_t joint, JointHealth health,
                                 std::uint16_t fault_code) noexcept {
  if (joint >= n_) return Result::error;
  health_[joint] = health;
  fault_code_[joint] = health == JointHealth::ok ? std::uint16_t{0} : fault_code;
  // A faulted joint holds; a cleared one resumes from where it stands.
  target_[joint] = position_[joint];
  return Result::ok;
}

double LoopbackBus::actual_position_rad(std::size_t joint) const noexcept {
  return joint < n_ ? position_[joint] : 0.0;
}

void LoopbackBus::update_gain() noexcept {
  // Exact discretisation of dx/dt = (u - x) / tau for a command held over one period.
  gain_ = (tau_s_ > 0.0 && dt_s_ > 0.0) ? 1.0 - std::exp(-dt_s_ / tau_s_) : 1.0;
}

void LoopbackBus::hold_all() noexcept {
  for (std::size_t i = 0; i < n_; ++i) target_[i] = position_[i];
}

Result LoopbackBus::on_configure(const BusConfig& config) {
  for (std::size_t i = 0; i < config.joint_count; ++i) {
    if (!(std::abs(config.initial_position_rad[i]) <= kMaxPositionRad)) return Result::error;
  }
  n_ = config.joint_count;
  dt_s_ = static_cast<double>(config.cycle_period_us) * 1e-6;
  update_gain();
  cycles_ = 0;
  writes_ = 0;
  for (std::size_t i = 0; i < kMaxJoints; ++i) {
    position_[i] = i < n_ ? config.initial_position_rad[i] : 0.0;
    target_[i] = position_[i];
    offset_[i] = 0.0;
    health_[i] = JointHealth::ok;
    fault_code_[i] = 0;
  }
  return Result::ok;
}

Result LoopbackBus::on_activate() {
  hold_all();
  return Result::ok;
}

Result LoopbackBus::on_read(std::uint64_t /*now_us*/, JointState* states) {
  ++cycles_;
  for (std::size_t i = 0; i < n_; ++i) {
    const double before = position_[i];
    if (health_[i] == JointHealth::ok) {
      // gain 1 (no lag) assigns, so the state equals the command bit for bit.
      position_[i] = gain_ >= 1.0 ? target_[i] : position_[i] + gain_ * (target_[i] - position_[i]);
    }
    states[i].position_rad = position_[i] + offset_[i];
    states[i].velocity_rad_s = (position_[i] - before) / dt_s_;
    states[i].health = health_[i];
    states[i].fault_code = fault_code_[i];
  }
  return Result::ok;
}

Result LoopbackBus::on_write(std::uint64_t /*now_us*/, const JointCommand* commands) {
  ++writes_;
  // All or nothing: a refused command moves no joint.
  for (std::size_t i = 0; i < n_; ++i) {
    if (!(std::abs(commands[i].position_rad) <= kMaxPositionRad)) return Result::error;
  }
  for (std::size_t i = 0; i < n_; ++i) {
    if (health_[i] == JointHealth::ok) target_[i] = commands[i].position_rad;
  }
  return Result::ok;
}

Result LoopbackBus::on_deactivate() {
  hold_all();
  return Result::ok;
}

Result LoopbackBus::on_cleanup() {
  n_ = 0;
  dt_s_ = 0.0;
  update_gain();
  return Result::ok;
}

}  // namespace cfik::hal
