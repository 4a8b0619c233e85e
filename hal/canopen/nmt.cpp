#include "cfik_hal/canopen/nmt.hpp"

#include "cfik_hal/canopen/cob_id.hpp"
#include "frame_checks.hpp"

namespace cfik::hal::canopen {

namespace {

bool defined_command(std::uint8_t c) noexcept {
  return c == 0x01u || c == 0x02u || c == 0x80u || c == 0x81u || c == 0x82u;
}

bool defined_state(std::uint8_t s) noexcept {
  return s == 0x00u || s == 0x04u || s == 0x05u || s == 0x7Fu;
}

}  // namespace

CodecStatus encode_nmt(NmtCommand command, std::uint8_t node, CanFrame* out) noexcept {
  const auto c = static_cast<std::uint8_t>(command);
  if (out == nullptr || !defined_command(c) || node > kMaxNodeId) return CodecStatus::bad_argument;
  *out = CanFrame{};
  out->id = cob::kNmt;
  out->len = 2;
  out->data[0] = c;
  out->data[1] = node;
  return CodecStatus::ok;
}

CodecStatus decode_nmt(const CanFrame& frame, NmtMessage* out) noexcept {
  const CodecStatus s = detail::check_frame(frame, cob::kNmt, 2);
  if (s != CodecStatus::ok) return s;
  if (!defined_command(frame.data[0]) || frame.data[1] > kMaxNodeId) return CodecStatus::bad_content;
  if (out == nullptr) return CodecStatus::bad_argument;
  out->command = static_cast<NmtCommand>(frame.data[0]);
  out->node = frame.data[1];
  return CodecStatus::ok;
}

CodecStatus encode_sync(CanFrame* out) noexcept {
  if (out == nullptr) return CodecStatus::bad_argument;
  *out = CanFrame{};
  out->id = cob::kSync;
  return CodecStatus::ok;
}

CodecStatus encode_sync(std::uint8_t counter, CanFrame* out) noexcept {
  if (out == nullptr || counter < 1u || counter > kMaxSyncCounter) return CodecStatus::bad_argument;
  *out = CanFrame{};
  out->id = cob::kSync;
  out->len = 1;
  out->data[0] = counter;
  return CodecStatus::ok;
}

CodecStatus decode_sync(const CanFrame& frame, SyncMessage* out) noexcept {
  if (!detail::is_data_frame(frame)) return CodecStatus::not_data_frame;
  if (frame.id != cob::kSync) return CodecStatus::wrong_id;
  if (frame.len > 1u) return CodecStatus::wrong_length;
  if (frame.len == 1u && (frame.data[0] < 1u || frame.data[0] > kMaxSyncCounter)) {
    return CodecStatus::bad_content;
  }
  if (out == nullptr) return CodecStatus::bad_argument;
  out->has_counter = frame.len == 1u;
  out->counter = out->has_counter ? frame.data[0] : std::uint8_t{0};
  return CodecStatus::ok;
}

CodecStatus encode_heartbeat(std::uint8_t node, NmtState state, CanFrame* out) noexcept {
  const auto s = static_cast<std::uint8_t>(state);
  if (out == nullptr || !valid_node_id(node) || !defined_state(s)) return CodecStatus::bad_argument;
  *out = CanFrame{};
  out->id = heartbeat_cob_id(node);
  out->len = 1;
  out->data[0] = s;
  return CodecStatus::ok;
}

CodecStatus decode_heartbeat(const CanFrame& frame, Heartbeat* out) noexcept {
  if (!detail::is_data_frame(frame)) return CodecStatus::not_data_frame;
  const CobId c = classify_cob_id(frame.id);
  if (c.kind != CobKind::heartbeat) return CodecStatus::wrong_id;
  if (frame.len != 1u) return CodecStatus::wrong_length;
  if (!defined_state(frame.data[0])) return CodecStatus::bad_content;
  if (out == nullptr) return CodecStatus::bad_argument;
  out->node = c.node;
  out->state = static_cast<NmtState>(frame.data[0]);
  return CodecStatus::ok;
}

}  // namespace cfik::hal::canopen
