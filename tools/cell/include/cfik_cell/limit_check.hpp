// The cell's check of one joint in one cycle against its position and velocity limits: the
// report's "limit violations". It looks at the true motion and at the command, because with a
// lag the joints follow only part of a command, and a command beyond a limit or v_max dt would
// not show in the motion. Not real-time code.
#pragma once

#include <cmath>

namespace cfik::cell {

struct JointCycle {
  double q_rad = 0.0;       ///< the joint now (the truth, which is also the loop's reading on the loopback bus)
  double q_prev_rad = 0.0;  ///< the joint one cycle earlier
  double q_cmd_rad = 0.0;   ///< what the loop commanded this cycle
  /// The cycle held (hold or invalid input): a bus fault re-sends the last accepted command,
  /// which is bounded by the limits but not by v_max dt from this reading.
  bool hold = false;
};

struct JointBounds {
  double q_min_rad = 0.0, q_max_rad = 0.0, v_max_rad_s = 0.0;
  /// One count of a quantised reading (0 = exact): a reading is within half a count of the truth.
  double resolution_rad = 0.0;
};

/// True when the joint was outside a limit, moved more than v_max dt, was commanded outside a
/// limit, or (not holding) was commanded more than v_max dt from where it stands. The
/// tolerances are rounding only (1e-9 rad, a relative 1e-9 of v_max dt) plus the resolution.
inline bool violates_limits(const JointCycle& c, const JointBounds& b, double dt_s) {
  const double lo = b.q_min_rad - 1e-9 - 0.5 * b.resolution_rad;
  const double hi = b.q_max_rad + 1e-9 + 0.5 * b.resolution_rad;
  const double step = b.v_max_rad_s * dt_s * (1.0 + 1e-9) + 1e-12 + b.resolution_rad;
  // Written so that a NaN anywhere is a violation.
  const bool inside = c.q_rad >= lo && c.q_rad <= hi;
  const bool slow = std::abs(c.q_rad - c.q_prev_rad) <= step;
  const bool command_inside = c.q_cmd_rad >= lo && c.q_cmd_rad <= hi;
  const bool command_slow = c.hold || std::abs(c.q_cmd_rad - c.q_rad) <= step;
  return !(inside && slow && command_inside && command_slow);
}

}  // namespace cfik::cell
