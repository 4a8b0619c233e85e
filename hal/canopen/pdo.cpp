#include "cfik_hal/canopen/pdo.hpp"

#include "cfik_hal/canopen/byte_order.hpp"
#include "cfik_hal/canopen/cia402.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "frame_checks.hpp"

namespace cfik::hal::canopen {

namespace {

// Both PDOs share one layout: a u16 word, then an i32 position.
void pack(std::uint32_t id, std::uint16_t word, std::int32_t position, CanFrame* out) noexcept {
  *out = CanFrame{};
  out->id = id;
  out->len = kCspPdoLength;
  put_u16_le(out->data, word);
  put_i32_le(out->data + 2, position);
}

}  // namespace

CodecStatus encode_rpdo(std::uint8_t pdo, std::uint8_t node, const CspCommand& cmd, CanFrame* out) noexcept {
  if (out == nullptr || !valid_pdo_number(pdo) || !valid_node_id(node)) return CodecStatus::bad_argument;
  pack(rpdo_cob_id(pdo, node), cmd.controlword, cmd.target_position, out);
  return CodecStatus::ok;
}

CodecStatus decode_rpdo(const CanFrame& frame, std::uint8_t pdo, std::uint8_t node, CspCommand* out) noexcept {
  if (!valid_pdo_number(pdo) || !valid_node_id(node)) return CodecStatus::bad_argument;
  const CodecStatus s = detail::check_frame(frame, rpdo_cob_id(pdo, node), kCspPdoLength);
  if (s != CodecStatus::ok) return s;
  if (out == nullptr) return CodecStatus::bad_argument;
  out->controlword = get_u16_le(frame.data);
  out->target_position = get_i32_le(frame.data + 2);
  return CodecStatus::ok;
}

CodecStatus encode_tpdo(std::uint8_t pdo, std::uint8_t node, const CspFeedback& fb, CanFrame* out) noexcept {
  if (out == nullptr || !valid_pdo_number(pdo) || !valid_node_id(node)) return CodecStatus::bad_argument;
  pack(tpdo_cob_id(pdo, node), fb.statusword, fb.position_actual, out);
  return CodecStatus::ok;
}

CodecStatus decode_tpdo(const CanFrame& frame, std::uint8_t pdo, std::uint8_t node, CspFeedback* out) noexcept {
  if (!valid_pdo_number(pdo) || !valid_node_id(node)) return CodecStatus::bad_argument;
  const CodecStatus s = detail::check_frame(frame, tpdo_cob_id(pdo, node), kCspPdoLength);
  if (s != CodecStatus::ok) return s;
  const std::uint16_t statusword = get_u16_le(frame.data);
  if (decode_statusword(statusword) == Cia402State::unknown) return CodecStatus::bad_content;
  if (out == nullptr) return CodecStatus::bad_argument;
  out->statusword = statusword;
  out->position_actual = get_i32_le(frame.data + 2);
  return CodecStatus::ok;
}

}  // namespace cfik::hal::canopen
