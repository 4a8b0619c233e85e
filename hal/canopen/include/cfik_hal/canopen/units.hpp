// Joint units <-> drive units, per joint. The scaling belongs to the bus configuration:
//   counts = round(zero_offset_counts + direction * position_rad * counts_per_rad)
//   position_rad = direction * (counts - zero_offset_counts) / counts_per_rad
// (round: to the nearest count, ties away from zero).
// The count difference is taken in 64 bits, so no int32 wrap ever happens on the way in;
// on the way out, values beyond the int32 range saturate at its ends and say so.
#pragma once

#include <cstdint>

namespace cfik::hal::canopen {

struct JointScaling {
  double counts_per_rad = 1.0;          ///< > 0 and finite; encoder counts per joint radian
                                        ///< (gear ratio included)
  std::int8_t direction = 1;            ///< +1 or -1: the drive's positive sense vs the joint's
  std::int32_t zero_offset_counts = 0;  ///< the drive's count at joint angle 0
};

/// Fixed meanings: ok; saturated = the exact value was outside int32, the result is the
/// nearest end (INT32_MIN / INT32_MAX); invalid = non-finite input or invalid scaling,
/// nothing written.
enum class UnitStatus : std::uint8_t { ok, saturated, invalid };

/// counts_per_rad finite and > 0, direction +1 or -1. Check at configure time.
/// Real-time safe: yes.
bool valid_scaling(const JointScaling& s) noexcept;

/// Joint position (rad) -> drive position (counts). Real-time safe: yes.
UnitStatus radians_to_counts(const JointScaling& s, double position_rad, std::int32_t* counts) noexcept;

/// Drive position (counts) -> joint position (rad); ok for every int32 with a valid scaling.
/// Real-time safe: yes.
UnitStatus counts_to_radians(const JointScaling& s, std::int32_t counts, double* position_rad) noexcept;

/// Joint velocity (rad/s) -> drive velocity (counts/s, 0x60FF); no offset. Real-time safe: yes.
UnitStatus rad_s_to_counts_per_s(const JointScaling& s, double velocity_rad_s, std::int32_t* counts_per_s) noexcept;

/// Drive velocity (counts/s, 0x606C) -> joint velocity (rad/s). Real-time safe: yes.
UnitStatus counts_per_s_to_rad_s(const JointScaling& s, std::int32_t counts_per_s, double* velocity_rad_s) noexcept;

}  // namespace cfik::hal::canopen
