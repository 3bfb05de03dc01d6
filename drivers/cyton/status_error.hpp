#pragma once
// The error byte of a protocol 1.0 status packet, bit by bit (reference/cyton-dynamixel.md,
// "Status error bits": 6 instruction, 5 overload, 4 checksum, 3 range, 2 overheating, 1 angle
// limit, 0 input voltage; bit 7 is unused).

#include <cstddef>
#include <cstdint>

namespace fidseek::drivers::dynamixel {

namespace status_error {
inline constexpr std::uint8_t kInputVoltage = 1U << 0U;
inline constexpr std::uint8_t kAngleLimit = 1U << 1U;
inline constexpr std::uint8_t kOverheating = 1U << 2U;
inline constexpr std::uint8_t kRange = 1U << 3U;
inline constexpr std::uint8_t kChecksum = 1U << 4U;
inline constexpr std::uint8_t kOverload = 1U << 5U;
inline constexpr std::uint8_t kInstruction = 1U << 6U;
inline constexpr std::uint8_t kAll = 0x7F;
}  // namespace status_error

// Name of one error bit ("overload", ...); "unknown" for bit 7 or a value that is not one bit.
[[nodiscard]] const char* status_error_name(std::uint8_t bit);

// Writes the names of every bit set in `error`, highest bit first, joined by ", " ("overload,
// overheating"), or "none" when no bit is set, into buffer (always NUL-terminated when size > 0).
// Returns the length the full text needs, like snprintf: a result >= size means it was cut.
std::size_t format_status_error(std::uint8_t error, char* buffer, std::size_t size);

}  // namespace fidseek::drivers::dynamixel
