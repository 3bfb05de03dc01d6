#pragma once
// Host -> robot commands: encoding with the three argument types (reference/pioneer-arcos.md,
// "Framing": 0x3B positive int, 0x1B negative int sent as its magnitude, 0x2B string with a
// length byte), and the inverse for the controller emulator.

#include <cstddef>
#include <cstdint>

#include "drivers/pioneer/arcos_frame.hpp"
#include "drivers/pioneer/arcos_protocol.hpp"

namespace fidseek::drivers::arcos {

// Command without argument, e.g. OPEN -> FA FB 03 01 00 01.
[[nodiscard]] EncodeStatus encode_command(Command command, Frame& out);
// Command with a signed integer, |value| <= 0x7FFF, e.g. VEL -200 -> FA FB 06 0B 1B C8 00 D3 1B.
[[nodiscard]] EncodeStatus encode_int_command(Command command, std::int32_t value, Frame& out);
// Command with a string argument of `length` bytes (<= 199).
[[nodiscard]] EncodeStatus encode_string_command(Command command, const char* text,
                                                 std::size_t length, Frame& out);

enum class ArgumentKind { kNone, kInteger, kString };

// A decoded command. `text` points into the Packet it was decoded from.
struct DecodedCommand {
  std::uint8_t id = 0;
  ArgumentKind kind = ArgumentKind::kNone;
  std::int32_t value = 0;
  const std::uint8_t* text = nullptr;
  std::size_t text_length = 0;
};

enum class CommandDecodeStatus {
  kOk,
  kEmpty,                // no command byte
  kUnknownArgumentType,  // byte after the command is not 0x3B, 0x1B or 0x2B
  kTruncatedArgument,    // fewer argument bytes than the type announces
  kTrailingBytes,        // bytes left after a complete argument
};

[[nodiscard]] const char* to_string(CommandDecodeStatus status);

[[nodiscard]] CommandDecodeStatus decode_command(const Packet& packet, DecodedCommand& out);

}  // namespace fidseek::drivers::arcos
