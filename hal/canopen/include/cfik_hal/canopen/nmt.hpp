// CiA 301 network management, SYNC and heartbeat messages: encoders and validating decoders.
#pragma once

#include <cstdint>

#include "cfik_hal/can_frame.hpp"
#include "cfik_hal/canopen/codec_status.hpp"

namespace cfik::hal::canopen {

/// NMT command specifiers (byte 0 of COB-ID 0x000).
enum class NmtCommand : std::uint8_t {
  start = 0x01,
  stop = 0x02,
  enter_pre_operational = 0x80,
  reset_node = 0x81,
  reset_communication = 0x82,
};

/// NMT states as a heartbeat reports them (byte 0 of COB-ID 0x700 + node).
enum class NmtState : std::uint8_t {
  boot_up = 0x00,
  stopped = 0x04,
  operational = 0x05,
  pre_operational = 0x7F,
};

inline constexpr std::uint8_t kNmtAllNodes = 0;    // NMT node field: every node
inline constexpr std::uint8_t kMaxSyncCounter = 240;  // CiA 301: SYNC counter 1..240

struct NmtMessage {
  NmtCommand command = NmtCommand::start;
  std::uint8_t node = 0;  ///< 0 = all nodes, else 1..127
};

struct SyncMessage {
  bool has_counter = false;
  std::uint8_t counter = 0;  ///< 1..240 when has_counter
};

struct Heartbeat {
  std::uint8_t node = 0;  ///< 1..127, from the COB-ID
  NmtState state = NmtState::boot_up;
};

// Encoders write *out only on ok. Decoders write *out only on ok. Real-time safe: yes (all).

/// {0x000, len 2, [command, node]}; node 0 (all) or 1..127.
CodecStatus encode_nmt(NmtCommand command, std::uint8_t node, CanFrame* out) noexcept;
/// Checks id 0x000, len 2, a defined command and node 0..127.
CodecStatus decode_nmt(const CanFrame& frame, NmtMessage* out) noexcept;

/// {0x080, len 0} without a counter.
CodecStatus encode_sync(CanFrame* out) noexcept;
/// {0x080, len 1, [counter]} with counter 1..240.
CodecStatus encode_sync(std::uint8_t counter, CanFrame* out) noexcept;
/// Checks id 0x080, len 0 or 1, counter 1..240.
CodecStatus decode_sync(const CanFrame& frame, SyncMessage* out) noexcept;

/// {0x700 + node, len 1, [state]}; node 1..127.
CodecStatus encode_heartbeat(std::uint8_t node, NmtState state, CanFrame* out) noexcept;
/// Checks id 0x701..0x77F, len 1, a defined state (boot-up, stopped, operational, pre-op).
CodecStatus decode_heartbeat(const CanFrame& frame, Heartbeat* out) noexcept;

}  // namespace cfik::hal::canopen
