#pragma once
// ARCOS packet checksum (reference/pioneer-arcos.md, "Framing"): over the N - 2 body bytes, sum
// big-endian byte pairs into 16 bits; if one byte is left over, XOR it into the low byte. The
// result is sent high byte first.

#include <cstddef>
#include <cstdint>

namespace fidseek::drivers::arcos {

[[nodiscard]] constexpr std::uint16_t checksum(const std::uint8_t* body, std::size_t n) {
  std::uint32_t c = 0;
  std::size_t i = 0;
  while (n > 1) {
    c = (c + ((static_cast<std::uint32_t>(body[i]) << 8) | body[i + 1])) & 0xFFFFu;
    i += 2;
    n -= 2;
  }
  if (n == 1) {
    c ^= body[i];
  }
  return static_cast<std::uint16_t>(c);
}

}  // namespace fidseek::drivers::arcos
