// cfik::hal::CanFrame: one classic CAN frame as every transport and codec sees it. OS-free.
#pragma once

#include <cstdint>

namespace cfik::hal {

inline constexpr std::uint32_t kCanStandardIdMask = 0x7FFu;       // 11-bit ids
inline constexpr std::uint32_t kCanExtendedIdMask = 0x1FFFFFFFu;  // 29-bit ids
inline constexpr std::uint8_t kCanMaxDataLength = 8;

struct CanFrame {
  /// Data / remote frames: the 11-bit (or, with `extended`, 29-bit) identifier.
  /// Error frames: the error class bits (can_error::k*), see below.
  std::uint32_t id = 0;
  /// Data length 0..8. A received value is never trusted: codecs check it before use.
  std::uint8_t len = 0;
  bool rtr = false;       ///< Remote transmission request (no data).
  bool err = false;       ///< Error frame reported by the controller (receive only).
  bool extended = false;  ///< 29-bit identifier.
  std::uint8_t data[kCanMaxDataLength] = {};
  /// Receive time in microseconds (SocketCAN: wall clock of the kernel's receive timestamp;
  /// memory bus: the bus clock). 0 when unknown. Ignored by send().
  std::uint64_t timestamp_us = 0;
};

/// Whether a frame may be handed to CanTransport::send(): not an error frame, id within its
/// format's range, len <= 8. Real-time safe: yes.
constexpr bool valid_for_send(const CanFrame& f) noexcept {
  if (f.err || f.len > kCanMaxDataLength) return false;
  return f.id <= (f.extended ? kCanExtendedIdMask : kCanStandardIdMask);
}

/// A standard-id data frame with the given payload (len clamped to 8; data holds at least that
/// many bytes). Real-time safe: yes.
inline CanFrame make_can_frame(std::uint32_t id, const std::uint8_t* data, std::uint8_t len) noexcept {
  CanFrame f;
  f.id = id;
  f.len = len > kCanMaxDataLength ? kCanMaxDataLength : len;
  for (std::uint8_t i = 0; i < f.len; ++i) f.data[i] = data[i];
  return f;
}

/// Error frames: `id` holds these class bits (values equal Linux's CAN_ERR_* in
/// <linux/can/error.h>, checked at compile time by the SocketCAN transport); data[1] holds
/// controller details when kController is set.
namespace can_error {
inline constexpr std::uint32_t kTxTimeout = 0x001;
inline constexpr std::uint32_t kLostArbitration = 0x002;
inline constexpr std::uint32_t kController = 0x004;  ///< details in data[1] (kCtrl*)
inline constexpr std::uint32_t kProtocol = 0x008;
inline constexpr std::uint32_t kTransceiver = 0x010;
inline constexpr std::uint32_t kNoAck = 0x020;
inline constexpr std::uint32_t kBusOff = 0x040;
inline constexpr std::uint32_t kBusError = 0x080;
inline constexpr std::uint32_t kRestarted = 0x100;

inline constexpr std::uint8_t kCtrlRxOverflow = 0x01;
inline constexpr std::uint8_t kCtrlTxOverflow = 0x02;
inline constexpr std::uint8_t kCtrlRxWarning = 0x04;
inline constexpr std::uint8_t kCtrlTxWarning = 0x08;
inline constexpr std::uint8_t kCtrlRxPassive = 0x10;
inline constexpr std::uint8_t kCtrlTxPassive = 0x20;
inline constexpr std::uint8_t kCtrlActive = 0x40;
}  // namespace can_error

}  // namespace cfik::hal
