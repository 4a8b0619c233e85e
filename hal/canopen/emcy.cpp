#include "cfik_hal/canopen/emcy.hpp"

#include "cfik_hal/canopen/byte_order.hpp"
#include "cfik_hal/canopen/cob_id.hpp"
#include "frame_checks.hpp"

namespace cfik::hal::canopen {

CodecStatus encode_emcy(const Emcy& emcy, CanFrame* out) noexcept {
  if (out == nullptr || !valid_node_id(emcy.node)) return CodecStatus::bad_argument;
  *out = CanFrame{};
  out->id = emcy_cob_id(emcy.node);
  out->len = kEmcyLength;
  put_u16_le(out->data, emcy.error_code);
  out->data[2] = emcy.error_register;
  for (int i = 0; i < 5; ++i) out->data[3 + i] = emcy.vendor[i];
  return CodecStatus::ok;
}

CodecStatus decode_emcy(const CanFrame& frame, Emcy* out) noexcept {
  if (!detail::is_data_frame(frame)) return CodecStatus::not_data_frame;
  const CobId c = classify_cob_id(frame.id);
  if (c.kind != CobKind::emcy) return CodecStatus::wrong_id;
  if (frame.len != kEmcyLength) return CodecStatus::wrong_length;
  if (out == nullptr) return CodecStatus::bad_argument;
  out->node = c.node;
  out->error_code = get_u16_le(frame.data);
  out->error_register = frame.data[2];
  for (int i = 0; i < 5; ++i) out->vendor[i] = frame.data[3 + i];
  return CodecStatus::ok;
}

}  // namespace cfik::hal::canopen
