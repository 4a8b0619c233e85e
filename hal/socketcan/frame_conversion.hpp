// Between cfik's OS-free CanFrame and Linux's struct can_frame, and the SO_RXQ_OVFL drop
// counter: pure functions, so the mapping is tested on any Linux host (no CAN support needed).
// Internal to the SocketCAN backend. Real-time safe: yes (all of them).
#pragma once

#include <linux/can.h>
#include <sys/time.h>

#include <cstdint>
#include <cstring>

#include "cfik_hal/can_frame.hpp"

namespace cfik::hal::socketcan_detail {

/// A frame valid_for_send() accepted, as the kernel takes it: id with the EFF / RTR flags.
inline can_frame to_linux(const CanFrame& frame) noexcept {
  can_frame cf{};
  cf.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0u) | (frame.rtr ? CAN_RTR_FLAG : 0u);
  cf.len = frame.len;
  std::memcpy(cf.data, frame.data, frame.len);
  return cf;
}

/// A received can_frame: an error frame keeps its class bits as id (err = true); otherwise the
/// id is masked to 11 or 29 bits. The length is clamped to 8 (the kernel never gives more on a
/// classic socket; a corrupt value must not overrun data).
inline CanFrame from_linux(const can_frame& cf) noexcept {
  CanFrame f;
  if ((cf.can_id & CAN_ERR_FLAG) != 0u) {
    f.err = true;
    f.id = cf.can_id & CAN_ERR_MASK;
  } else {
    f.extended = (cf.can_id & CAN_EFF_FLAG) != 0u;
    f.rtr = (cf.can_id & CAN_RTR_FLAG) != 0u;
    f.id = cf.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  }
  f.len = cf.len > kCanMaxDataLength ? kCanMaxDataLength : cf.len;
  std::memcpy(f.data, cf.data, f.len);
  return f;
}

/// SO_TIMESTAMP's timeval in microseconds.
inline std::uint64_t timestamp_us(const timeval& tv) noexcept {
  return static_cast<std::uint64_t>(tv.tv_sec) * 1000000u + static_cast<std::uint64_t>(tv.tv_usec);
}

/// Frames the socket dropped between two SO_RXQ_OVFL readings (a 32-bit counter that wraps).
inline std::uint32_t drops_since(std::uint32_t previous, std::uint32_t now) noexcept {
  return now - previous;  // unsigned: modulo 2^32
}

}  // namespace cfik::hal::socketcan_detail
