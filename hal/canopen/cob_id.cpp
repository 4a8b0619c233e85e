#include "cfik_hal/canopen/cob_id.hpp"

namespace cfik::hal::canopen {

CobId classify_cob_id(std::uint32_t id) noexcept {
  CobId c;
  if (id > 0x7FFu) return c;
  if (id == cob::kNmt) {
    c.kind = CobKind::nmt;
    return c;
  }
  if (id == cob::kSync) {
    c.kind = CobKind::sync;
    return c;
  }
  if (id == cob::kTime) {
    c.kind = CobKind::time;
    return c;
  }
  const std::uint32_t function = id & 0x780u;  // the 4-bit function code, shifted
  const auto node = static_cast<std::uint8_t>(id & 0x7Fu);
  if (!valid_node_id(node)) return c;
  c.node = node;
  switch (function) {
    case 0x080u:
      c.kind = CobKind::emcy;
      break;
    case 0x180u:
    case 0x280u:
    case 0x380u:
    case 0x480u:
      c.kind = CobKind::tpdo;
      c.pdo = static_cast<std::uint8_t>((function - 0x180u) / 0x100u + 1u);
      break;
    case 0x200u:
    case 0x300u:
    case 0x400u:
    case 0x500u:
      c.kind = CobKind::rpdo;
      c.pdo = static_cast<std::uint8_t>((function - 0x200u) / 0x100u + 1u);
      break;
    case 0x580u:
      c.kind = CobKind::sdo_tx;
      break;
    case 0x600u:
      c.kind = CobKind::sdo_rx;
      break;
    case 0x700u:
      c.kind = CobKind::heartbeat;
      break;
    default:
      c.node = 0;
      break;
  }
  return c;
}

}  // namespace cfik::hal::canopen
