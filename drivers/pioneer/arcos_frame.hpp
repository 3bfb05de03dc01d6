#pragma once
// Fixed-size containers for one ARCOS frame on the wire and one decoded packet body, and the
// framing of a body (header, N, checksum). No heap: both are std::array plus a size.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/pioneer/arcos_protocol.hpp"

namespace fidseek::drivers::arcos {

// Bytes as sent: FA FB N body CK_hi CK_lo.
struct Frame {
  std::array<std::uint8_t, kMaxFrameSize> bytes{};
  std::size_t size = 0;

  [[nodiscard]] const std::uint8_t* data() const { return bytes.data(); }
};

// A received packet with framing removed: body[0] is the command number or SIP type.
struct Packet {
  std::array<std::uint8_t, kMaxBodySize> body{};
  std::size_t size = 0;

  [[nodiscard]] std::uint8_t id() const { return body[0]; }
};

enum class EncodeStatus {
  kOk,
  kEmptyBody,        // a body needs at least the command byte (N >= 3)
  kBodyTooLong,      // N would exceed 204
  kValueOutOfRange,  // integer magnitude above 0x7FFF
  kStringTooLong,    // string argument above 199 bytes
};

[[nodiscard]] const char* to_string(EncodeStatus status);

// Frames `n` body bytes: FA FB, N = n + 2, the body, the checksum high byte first.
[[nodiscard]] EncodeStatus frame_body(const std::uint8_t* body, std::size_t n, Frame& out);

}  // namespace fidseek::drivers::arcos
