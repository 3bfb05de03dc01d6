#include "drivers/pioneer/arcos_command.hpp"

#include <array>
#include <cstring>

namespace fidseek::drivers::arcos {

EncodeStatus encode_command(Command command, Frame& out) {
  const std::uint8_t body[1] = {static_cast<std::uint8_t>(command)};
  return frame_body(body, 1, out);
}

EncodeStatus encode_int_command(Command command, std::int32_t value, Frame& out) {
  out.size = 0;
  if (value > kMaxIntegerMagnitude || value < -kMaxIntegerMagnitude) {
    return EncodeStatus::kValueOutOfRange;
  }
  const bool negative = value < 0;
  const auto magnitude = static_cast<std::uint16_t>(negative ? -value : value);
  const std::uint8_t body[4] = {
      static_cast<std::uint8_t>(command),
      static_cast<std::uint8_t>(negative ? ArgumentType::kNegativeInt : ArgumentType::kPositiveInt),
      static_cast<std::uint8_t>(magnitude & 0xFFu), static_cast<std::uint8_t>(magnitude >> 8)};
  return frame_body(body, sizeof body, out);
}

EncodeStatus encode_string_command(Command command, const char* text, std::size_t length,
                                   Frame& out) {
  out.size = 0;
  if (length > kMaxStringArgument) {
    return EncodeStatus::kStringTooLong;
  }
  std::array<std::uint8_t, kMaxBodySize> body{};
  body[0] = static_cast<std::uint8_t>(command);
  body[1] = static_cast<std::uint8_t>(ArgumentType::kString);
  body[2] = static_cast<std::uint8_t>(length);
  if (length > 0) {
    std::memcpy(body.data() + 3, text, length);
  }
  return frame_body(body.data(), length + 3, out);
}

const char* to_string(CommandDecodeStatus status) {
  switch (status) {
    case CommandDecodeStatus::kOk:
      return "ok";
    case CommandDecodeStatus::kEmpty:
      return "empty packet";
    case CommandDecodeStatus::kUnknownArgumentType:
      return "unknown argument type";
    case CommandDecodeStatus::kTruncatedArgument:
      return "truncated argument";
    case CommandDecodeStatus::kTrailingBytes:
      return "bytes after the argument";
  }
  return "unknown decode status";
}

CommandDecodeStatus decode_command(const Packet& packet, DecodedCommand& out) {
  out = DecodedCommand{};
  if (packet.size == 0) {
    return CommandDecodeStatus::kEmpty;
  }
  out.id = packet.body[0];
  if (packet.size == 1) {
    return CommandDecodeStatus::kOk;
  }
  const std::uint8_t type = packet.body[1];
  if (type == static_cast<std::uint8_t>(ArgumentType::kPositiveInt) ||
      type == static_cast<std::uint8_t>(ArgumentType::kNegativeInt)) {
    if (packet.size < 4) {
      return CommandDecodeStatus::kTruncatedArgument;
    }
    const std::int32_t magnitude = packet.body[2] | (packet.body[3] << 8);
    out.kind = ArgumentKind::kInteger;
    out.value =
        type == static_cast<std::uint8_t>(ArgumentType::kNegativeInt) ? -magnitude : magnitude;
    return packet.size == 4 ? CommandDecodeStatus::kOk : CommandDecodeStatus::kTrailingBytes;
  }
  if (type == static_cast<std::uint8_t>(ArgumentType::kString)) {
    if (packet.size < 3 || packet.size < 3u + packet.body[2]) {
      return CommandDecodeStatus::kTruncatedArgument;
    }
    out.kind = ArgumentKind::kString;
    out.text_length = packet.body[2];
    out.text = packet.body.data() + 3;
    return packet.size == 3u + packet.body[2] ? CommandDecodeStatus::kOk
                                              : CommandDecodeStatus::kTrailingBytes;
  }
  return CommandDecodeStatus::kUnknownArgumentType;
}

}  // namespace fidseek::drivers::arcos
