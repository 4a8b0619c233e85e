#include "cfik_hal/canopen/codec_status.hpp"

namespace cfik::hal::canopen {

const char* to_string(CodecStatus status) noexcept {
  switch (status) {
    case CodecStatus::ok:
      return "ok";
    case CodecStatus::bad_argument:
      return "bad_argument";
    case CodecStatus::not_data_frame:
      return "not_data_frame";
    case CodecStatus::wrong_id:
      return "wrong_id";
    case CodecStatus::wrong_length:
      return "wrong_length";
    case CodecStatus::bad_content:
      return "bad_content";
  }
  return "?";
}

}  // namespace cfik::hal::canopen
