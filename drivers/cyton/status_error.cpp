#include "drivers/cyton/status_error.hpp"

#include <array>
#include <cstring>

namespace fidseek::drivers::dynamixel {

namespace {

struct NamedBit {
  std::uint8_t bit;
  const char* name;
};

// Highest bit first, so the most serious faults lead the text.
constexpr std::array<NamedBit, 7> kNamedBits{{
    {status_error::kInstruction, "instruction"},
    {status_error::kOverload, "overload"},
    {status_error::kChecksum, "checksum"},
    {status_error::kRange, "range"},
    {status_error::kOverheating, "overheating"},
    {status_error::kAngleLimit, "angle limit"},
    {status_error::kInputVoltage, "input voltage"},
}};

// Appends text at `length` without overrunning buffer; keeps counting the length it would need.
void append(const char* text, char* buffer, std::size_t size, std::size_t& length) {
  const std::size_t n = std::strlen(text);
  if (length + 1 < size) {
    const std::size_t room = size - 1 - length;
    std::memcpy(buffer + length, text, n < room ? n : room);
  }
  length += n;
  if (size > 0) {
    buffer[length < size ? length : size - 1] = '\0';
  }
}

}  // namespace

const char* status_error_name(std::uint8_t bit) {
  for (const NamedBit& named : kNamedBits) {
    if (named.bit == bit) {
      return named.name;
    }
  }
  return "unknown";
}

std::size_t format_status_error(std::uint8_t error, char* buffer, std::size_t size) {
  std::size_t length = 0;
  if (size > 0) {
    buffer[0] = '\0';
  }
  if (error == 0) {
    append("none", buffer, size, length);
    return length;
  }
  for (const NamedBit& named : kNamedBits) {
    if ((error & named.bit) != 0) {
      if (length > 0) {
        append(", ", buffer, size, length);
      }
      append(named.name, buffer, size, length);
    }
  }
  if ((error & 0x80U) != 0) {
    append(length > 0 ? ", unknown" : "unknown", buffer, size, length);
  }
  return length;
}

}  // namespace fidseek::drivers::dynamixel
