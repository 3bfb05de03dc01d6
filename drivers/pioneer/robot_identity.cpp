#include "drivers/pioneer/robot_identity.hpp"

#include <cstring>

#include "drivers/pioneer/arcos_protocol.hpp"

namespace fidseek::drivers::arcos {

const char* to_string(IdentityStatus status) {
  switch (status) {
    case IdentityStatus::kOk:
      return "ok";
    case IdentityStatus::kNotSync2:
      return "not a SYNC2 reply";
    case IdentityStatus::kMissingStrings:
      return "SYNC2 reply without name, class and subclass";
    case IdentityStatus::kStringTooLong:
      return "SYNC2 reply string too long";
  }
  return "unknown identity status";
}

IdentityStatus parse_sync2_reply(const Packet& packet, RobotIdentity& out) {
  out = RobotIdentity{};
  if (packet.size == 0 || packet.body[0] != static_cast<std::uint8_t>(Command::kSync2)) {
    return IdentityStatus::kNotSync2;
  }
  std::array<char, kMaxIdentityString + 1>* fields[3] = {&out.name, &out.robot_class,
                                                         &out.subclass};
  std::size_t at = 1;
  for (auto* field : fields) {
    if (at >= packet.size) {
      return IdentityStatus::kMissingStrings;
    }
    std::size_t length = 0;
    while (at + length < packet.size && packet.body[at + length] != 0) {
      ++length;
    }
    if (length > kMaxIdentityString) {
      return IdentityStatus::kStringTooLong;
    }
    std::memcpy(field->data(), packet.body.data() + at, length);
    (*field)[length] = '\0';
    at += length + 1;  // past the NUL (or the end of the body)
  }
  return IdentityStatus::kOk;
}

EncodeStatus encode_sync2_reply(const char* name, const char* robot_class, const char* subclass,
                                Frame& out) {
  out.size = 0;
  std::array<std::uint8_t, kMaxBodySize> body{};
  body[0] = static_cast<std::uint8_t>(Command::kSync2);
  std::size_t at = 1;
  for (const char* s : {name, robot_class, subclass}) {
    const std::size_t length = std::strlen(s);
    if (length > kMaxIdentityString) {
      return EncodeStatus::kStringTooLong;
    }
    if (at + length + 1 > body.size()) {
      return EncodeStatus::kBodyTooLong;
    }
    std::memcpy(body.data() + at, s, length);
    at += length;
    body[at++] = 0;
  }
  return frame_body(body.data(), at, out);
}

}  // namespace fidseek::drivers::arcos
