#include "cfik_hal/canopen/units.hpp"

#include <cmath>
#include <limits>

namespace cfik::hal::canopen {

namespace {

constexpr double kInt32Max = static_cast<double>(std::numeric_limits<std::int32_t>::max());
constexpr double kInt32Min = static_cast<double>(std::numeric_limits<std::int32_t>::min());

// Nearest int32 of a real value (which may be infinite, never NaN here), saturating.
UnitStatus to_int32(double exact, std::int32_t* out) noexcept {
  const double r = std::round(exact);
  if (r > kInt32Max) {
    *out = std::numeric_limits<std::int32_t>::max();
    return UnitStatus::saturated;
  }
  if (r < kInt32Min) {
    *out = std::numeric_limits<std::int32_t>::min();
    return UnitStatus::saturated;
  }
  *out = static_cast<std::int32_t>(r);  // integral and in range: exact
  return UnitStatus::ok;
}

}  // namespace

bool valid_scaling(const JointScaling& s) noexcept {
  return std::isfinite(s.counts_per_rad) && s.counts_per_rad > 0.0 &&
         (s.direction == 1 || s.direction == -1);
}

UnitStatus radians_to_counts(const JointScaling& s, double position_rad, std::int32_t* counts) noexcept {
  if (counts == nullptr || !valid_scaling(s) || !std::isfinite(position_rad)) return UnitStatus::invalid;
  const double delta = static_cast<double>(s.direction) * position_rad * s.counts_per_rad;
  return to_int32(static_cast<double>(s.zero_offset_counts) + delta, counts);
}

UnitStatus counts_to_radians(const JointScaling& s, std::int32_t counts, double* position_rad) noexcept {
  if (position_rad == nullptr || !valid_scaling(s)) return UnitStatus::invalid;
  const std::int64_t delta = static_cast<std::int64_t>(counts) - s.zero_offset_counts;  // no wrap
  *position_rad = static_cast<double>(s.direction) * static_cast<double>(delta) / s.counts_per_rad;
  return UnitStatus::ok;
}

UnitStatus rad_s_to_counts_per_s(const JointScaling& s, double velocity_rad_s, std::int32_t* counts_per_s) noexcept {
  if (counts_per_s == nullptr || !valid_scaling(s) || !std::isfinite(velocity_rad_s)) {
    return UnitStatus::invalid;
  }
  return to_int32(static_cast<double>(s.direction) * velocity_rad_s * s.counts_per_rad, counts_per_s);
}

UnitStatus counts_per_s_to_rad_s(const JointScaling& s, std::int32_t counts_per_s, double* velocity_rad_s) noexcept {
  if (velocity_rad_s == nullptr || !valid_scaling(s)) return UnitStatus::invalid;
  *velocity_rad_s = static_cast<double>(s.direction) * static_cast<double>(counts_per_s) / s.counts_per_rad;
  return UnitStatus::ok;
}

}  // namespace cfik::hal::canopen
