#include "drivers/pioneer/arcos_frame.hpp"

#include <cstring>

#include "drivers/pioneer/arcos_checksum.hpp"

namespace fidseek::drivers::arcos {

const char* to_string(EncodeStatus status) {
  switch (status) {
    case EncodeStatus::kOk:
      return "ok";
    case EncodeStatus::kEmptyBody:
      return "empty body";
    case EncodeStatus::kBodyTooLong:
      return "body longer than 202 bytes";
    case EncodeStatus::kValueOutOfRange:
      return "integer argument outside -32767..32767";
    case EncodeStatus::kStringTooLong:
      return "string argument longer than 199 bytes";
  }
  return "unknown encode status";
}

EncodeStatus frame_body(const std::uint8_t* body, std::size_t n, Frame& out) {
  out.size = 0;
  if (n == 0) {
    return EncodeStatus::kEmptyBody;
  }
  if (n > kMaxBodySize) {
    return EncodeStatus::kBodyTooLong;
  }
  out.bytes[0] = kHeader0;
  out.bytes[1] = kHeader1;
  out.bytes[2] = static_cast<std::uint8_t>(n + 2);
  std::memcpy(out.bytes.data() + 3, body, n);
  const std::uint16_t c = checksum(body, n);
  out.bytes[3 + n] = static_cast<std::uint8_t>(c >> 8);
  out.bytes[4 + n] = static_cast<std::uint8_t>(c & 0xFFu);
  out.size = n + 5;
  return EncodeStatus::kOk;
}

}  // namespace fidseek::drivers::arcos
