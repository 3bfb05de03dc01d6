#pragma once
// The SYNC2 echo: command byte 2 followed by three NUL-terminated strings, robot name, class and
// subclass (reference/pioneer-arcos.md, "Connecting"), e.g. Pioneer / Pioneer / p3dx-sh.

#include <array>
#include <cstddef>

#include "drivers/pioneer/arcos_frame.hpp"

namespace fidseek::drivers::arcos {

inline constexpr std::size_t kMaxIdentityString = 63;  // characters, without the NUL

struct RobotIdentity {
  std::array<char, kMaxIdentityString + 1> name{};
  std::array<char, kMaxIdentityString + 1> robot_class{};
  std::array<char, kMaxIdentityString + 1> subclass{};
};

enum class IdentityStatus {
  kOk,
  kNotSync2,        // first byte is not 2
  kMissingStrings,  // fewer than three strings
  kStringTooLong,   // a string longer than kMaxIdentityString
};

[[nodiscard]] const char* to_string(IdentityStatus status);

// The last string may end at the end of the body without its NUL.
[[nodiscard]] IdentityStatus parse_sync2_reply(const Packet& packet, RobotIdentity& out);

// The controller's side: body 02 name NUL class NUL subclass NUL.
[[nodiscard]] EncodeStatus encode_sync2_reply(const char* name, const char* robot_class,
                                              const char* subclass, Frame& out);

}  // namespace fidseek::drivers::arcos
