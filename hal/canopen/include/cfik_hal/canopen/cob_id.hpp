// CiA 301 predefined connection set: COB-IDs for 11-bit identifiers, node ids 1..127.
#pragma once

#include <cstdint>

namespace cfik::hal::canopen {

inline constexpr std::uint8_t kMinNodeId = 1;
inline constexpr std::uint8_t kMaxNodeId = 127;
inline constexpr std::uint8_t kMaxPdoNumber = 4;  // TPDO1..4, RPDO1..4

namespace cob {
inline constexpr std::uint32_t kNmt = 0x000;
inline constexpr std::uint32_t kSync = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;  // + node
inline constexpr std::uint32_t kTime = 0x100;
inline constexpr std::uint32_t kTpdo1Base = 0x180;  // TPDOn: 0x180 + 0x100 * (n - 1) + node
inline constexpr std::uint32_t kRpdo1Base = 0x200;  // RPDOn: 0x200 + 0x100 * (n - 1) + node
inline constexpr std::uint32_t kSdoTxBase = 0x580;  // server -> client
inline constexpr std::uint32_t kSdoRxBase = 0x600;  // client -> server
inline constexpr std::uint32_t kHeartbeatBase = 0x700;
}  // namespace cob

/// Range checks and COB-ID arithmetic (CiA 301 predefined connection set). Real-time safe: yes
/// (these six).
constexpr bool valid_node_id(std::uint8_t node) noexcept {
  return node >= kMinNodeId && node <= kMaxNodeId;
}
constexpr bool valid_pdo_number(std::uint8_t pdo) noexcept { return pdo >= 1 && pdo <= kMaxPdoNumber; }

/// COB-IDs for valid arguments; 0 (the NMT id, never a valid answer here) otherwise.
constexpr std::uint32_t tpdo_cob_id(std::uint8_t pdo, std::uint8_t node) noexcept {
  return valid_pdo_number(pdo) && valid_node_id(node) ? cob::kTpdo1Base + 0x100u * (pdo - 1u) + node : 0u;
}
constexpr std::uint32_t rpdo_cob_id(std::uint8_t pdo, std::uint8_t node) noexcept {
  return valid_pdo_number(pdo) && valid_node_id(node) ? cob::kRpdo1Base + 0x100u * (pdo - 1u) + node : 0u;
}
constexpr std::uint32_t emcy_cob_id(std::uint8_t node) noexcept {
  return valid_node_id(node) ? cob::kEmcyBase + node : 0u;
}
constexpr std::uint32_t heartbeat_cob_id(std::uint8_t node) noexcept {
  return valid_node_id(node) ? cob::kHeartbeatBase + node : 0u;
}

/// What an 11-bit identifier means in the predefined connection set.
enum class CobKind : std::uint8_t { nmt, sync, emcy, time, tpdo, rpdo, sdo_tx, sdo_rx, heartbeat, unknown };

struct CobId {
  CobKind kind = CobKind::unknown;
  std::uint8_t node = 0;  ///< 1..127 for per-node objects, 0 otherwise
  std::uint8_t pdo = 0;   ///< 1..4 for tpdo / rpdo, 0 otherwise
};

/// Classifies any 32-bit value (ids above 0x7FF are unknown). Real-time safe: yes.
CobId classify_cob_id(std::uint32_t id) noexcept;

}  // namespace cfik::hal::canopen
