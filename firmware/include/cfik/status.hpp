// The one result vocabulary of the solver and the control loop. Never exceptions.
#pragma once

#include <cstdint>

namespace cfik {

enum class Status : std::uint8_t {
  /// Task within tolerance and every constraint factor psi <= 0 (no predicted collision).
  converged = 0,
  /// Collision-free (all psi <= 0) and inside the limits, but the task tolerance was not met
  /// within the iteration budget. The output is safe to command.
  off_target,
  /// A collision is predicted even if the arm holds, and the returned step lowers the worst
  /// constraint factor relative to holding: the best evasive command found. Safe to command.
  evading,
  /// No acceptable step was found: the output is the input configuration (hold).
  hold,
  /// An input was NaN/Inf, a quaternion/rotation not orthonormal, a radius <= 0, dt <= 0, or
  /// the seed/current configuration outside the limits. Outputs are left at a safe value (the
  /// input configuration, clamped into the limits when it was finite).
  invalid_input,
  // A scene add beyond its capacity is the scene's own result (AddResult::capacity_exceeded),
  // not a step status.
};

/// A short, stable name for logs and CSV files. Real-time safe: yes.
constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::converged: return "converged";
    case Status::off_target: return "off_target";
    case Status::evading: return "evading";
    case Status::hold: return "hold";
    case Status::invalid_input: return "invalid_input";
  }
  return "unknown";
}

}  // namespace cfik
