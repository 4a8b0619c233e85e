// Little-endian field access for CANopen payloads (CiA 301: all multi-byte values are LE).
// Callers check the frame length first; these read and write exactly the bytes named.
// Real-time safe: yes (every function in this file).
#pragma once

#include <cstdint>

namespace cfik::hal::canopen {

constexpr void put_u16_le(std::uint8_t* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v & 0xFFu);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

constexpr std::uint16_t get_u16_le(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

constexpr void put_u32_le(std::uint8_t* p, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
}

constexpr std::uint32_t get_u32_le(const std::uint8_t* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

// Signed -> unsigned is modular by the standard; the way back avoids the (pre-C++20)
// implementation-defined narrowing.
constexpr void put_i32_le(std::uint8_t* p, std::int32_t v) noexcept {
  put_u32_le(p, static_cast<std::uint32_t>(v));
}

constexpr std::int32_t get_i32_le(const std::uint8_t* p) noexcept {
  const std::uint32_t u = get_u32_le(p);
  return u <= 0x7FFFFFFFu ? static_cast<std::int32_t>(u)
                          : static_cast<std::int32_t>(-static_cast<std::int64_t>(~u) - 1);
}

}  // namespace cfik::hal::canopen
