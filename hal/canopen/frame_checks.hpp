// Shared first checks of every CANopen decoder (private to hal/canopen).
#pragma once

#include <cstdint>

#include "cfik_hal/can_frame.hpp"
#include "cfik_hal/canopen/codec_status.hpp"

namespace cfik::hal::canopen::detail {

/// A classic 11-bit data frame? CANopen never uses remote, error or 29-bit frames here.
constexpr bool is_data_frame(const CanFrame& f) noexcept { return !f.err && !f.rtr && !f.extended; }

/// not_data_frame, then wrong_id, then wrong_length; ok when all pass.
constexpr CodecStatus check_frame(const CanFrame& f, std::uint32_t id, std::uint8_t len) noexcept {
  if (!is_data_frame(f)) return CodecStatus::not_data_frame;
  if (f.id != id) return CodecStatus::wrong_id;
  if (f.len != len) return CodecStatus::wrong_length;
  return CodecStatus::ok;
}

}  // namespace cfik::hal::canopen::detail
