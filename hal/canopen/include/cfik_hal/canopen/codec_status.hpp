// The one status every CANopen encoder and decoder returns. Decoders never assert and never
// read past the frame's length: any frame, whatever its id, len and bytes, gets a status.
#pragma once

#include <cstdint>

namespace cfik::hal::canopen {

enum class CodecStatus : std::uint8_t {
  ok,
  bad_argument,    ///< encoder: node id, PDO number or value out of range; nothing written
  not_data_frame,  ///< error frame, remote frame or 29-bit id: never a CANopen message here
  wrong_id,        ///< not the COB-ID this decoder expects
  wrong_length,    ///< len differs from the message's fixed length (or exceeds 8)
  bad_content,     ///< a field holds a value the protocol does not define
};

/// A short name for logs. Real-time safe: yes.
const char* to_string(CodecStatus status) noexcept;

}  // namespace cfik::hal::canopen
