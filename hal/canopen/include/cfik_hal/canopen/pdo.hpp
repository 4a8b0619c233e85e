// cfik's cyclic-synchronous-position PDOs (transmission type 1, one per SYNC), little-endian:
//   RPDO (master -> drive, COB-ID 0x200 + 0x100 (n-1) + node), 6 bytes:
//     [0..1] controlword 0x6040 (u16)   [2..5] target position 0x607A (i32, counts)
//   TPDO (drive -> master, COB-ID 0x180 + 0x100 (n-1) + node), 6 bytes:
//     [0..1] statusword 0x6041 (u16)    [2..5] position actual 0x6064 (i32, counts)
// The PDO number n (1..4) is part of the bus configuration; cfik's default is 1 for both.
// A synchronous RPDO received after SYNC k takes effect at SYNC k+1 (one-cycle latency).
#pragma once

#include <cstdint>

#include "cfik_hal/can_frame.hpp"
#include "cfik_hal/canopen/codec_status.hpp"

namespace cfik::hal::canopen {

inline constexpr std::uint8_t kCspPdoLength = 6;

struct CspCommand {        // RPDO payload
  std::uint16_t controlword = 0;
  std::int32_t target_position = 0;
};

struct CspFeedback {       // TPDO payload
  std::uint16_t statusword = 0;
  std::int32_t position_actual = 0;
};

// Encoders: pdo 1..4 and node 1..127, else bad_argument; write *out only on ok.
// Decoders: check data frame, id == the expected COB-ID for (pdo, node), len == 6, then the
// content: a TPDO whose statusword matches no CiA 402 state is bad_content; every RPDO
// payload is defined. Write *out only on ok. Real-time safe: yes (all).

CodecStatus encode_rpdo(std::uint8_t pdo, std::uint8_t node, const CspCommand& cmd, CanFrame* out) noexcept;
CodecStatus decode_rpdo(const CanFrame& frame, std::uint8_t pdo, std::uint8_t node, CspCommand* out) noexcept;
CodecStatus encode_tpdo(std::uint8_t pdo, std::uint8_t node, const CspFeedback& fb, CanFrame* out) noexcept;
CodecStatus decode_tpdo(const CanFrame& frame, std::uint8_t pdo, std::uint8_t node, CspFeedback* out) noexcept;

}  // namespace cfik::hal::canopen
