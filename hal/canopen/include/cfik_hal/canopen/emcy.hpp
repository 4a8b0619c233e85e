// CiA 301 emergency (EMCY) messages: COB-ID 0x080 + node, 8 bytes:
// error code (u16 LE), error register (0x1001, u8), 5 manufacturer-specific bytes.
#pragma once

#include <cstdint>

#include "cfik_hal/can_frame.hpp"
#include "cfik_hal/canopen/codec_status.hpp"

namespace cfik::hal::canopen {

inline constexpr std::uint8_t kEmcyLength = 8;
inline constexpr std::uint16_t kEmcyErrorReset = 0x0000;  // "error reset or no error"

struct Emcy {
  std::uint8_t node = 0;             ///< 1..127
  std::uint16_t error_code = 0;      ///< CiA 301 / 402 error code (e.g. 0x2310 over-current)
  std::uint8_t error_register = 0;   ///< object 0x1001 (bit 0 = generic error)
  std::uint8_t vendor[5] = {};       ///< manufacturer-specific
};

/// Error register bits (0x1001).
namespace error_register {
inline constexpr std::uint8_t kGeneric = 1u << 0;
inline constexpr std::uint8_t kCurrent = 1u << 1;
inline constexpr std::uint8_t kVoltage = 1u << 2;
inline constexpr std::uint8_t kTemperature = 1u << 3;
inline constexpr std::uint8_t kCommunication = 1u << 4;
inline constexpr std::uint8_t kDeviceProfile = 1u << 5;
inline constexpr std::uint8_t kManufacturer = 1u << 7;
}  // namespace error_register

/// Whether an EMCY clears the device's errors (error code 0). Real-time safe: yes.
constexpr bool is_error_reset(const Emcy& e) noexcept { return e.error_code == kEmcyErrorReset; }

/// Writes *out only on ok; node must be 1..127. Real-time safe: yes.
CodecStatus encode_emcy(const Emcy& emcy, CanFrame* out) noexcept;

/// Checks id 0x081..0x0FF (0x080 is SYNC: wrong_id) and len 8; every payload is defined.
/// Writes *out only on ok. Real-time safe: yes.
CodecStatus decode_emcy(const CanFrame& frame, Emcy* out) noexcept;

}  // namespace cfik::hal::canopen
