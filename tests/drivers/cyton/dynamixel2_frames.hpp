#pragma once
// Protocol 2.0 frames built in the tests, independently of the codec: the e-manual's table-driven
// CRC-16 ("CRC calculation": crc = (crc << 8) ^ table[((crc >> 8) ^ byte) & 0xFF], table of
// polynomial 0x8005 built here), and no byte stuffing (callers keep FF FF FD out of parameters).

#include <array>
#include <cstdint>
#include <vector>

namespace fidseek::test {

inline std::uint16_t emanual_crc16(const std::vector<std::uint8_t>& bytes) {
  std::array<std::uint16_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned value = i << 8U;
    for (int bit = 0; bit < 8; ++bit) {
      value = (value & 0x8000U) != 0 ? (value << 1U) ^ 0x8005U : value << 1U;
    }
    table[i] = static_cast<std::uint16_t>(value & 0xFFFFU);
  }
  unsigned crc = 0;
  for (const std::uint8_t byte : bytes) {
    crc = ((crc << 8U) ^ table[((crc >> 8U) ^ byte) & 0xFFU]) & 0xFFFFU;
  }
  return static_cast<std::uint16_t>(crc);
}

// FF FF FD 00 ID LEN_L LEN_H INST params CRC_L CRC_H, LEN = params + 3.
inline std::vector<std::uint8_t> frame2(std::uint8_t id, std::uint8_t instruction,
                                        const std::vector<std::uint8_t>& params) {
  const std::size_t length = params.size() + 3;
  std::vector<std::uint8_t> out{0xFF,
                                0xFF,
                                0xFD,
                                0x00,
                                id,
                                static_cast<std::uint8_t>(length & 0xFFU),
                                static_cast<std::uint8_t>(length >> 8U),
                                instruction};
  for (const std::uint8_t byte : params) {
    out.push_back(byte);  // (vector::insert trips GCC 12's -Warray-bounds here)
  }
  const std::uint16_t crc = emanual_crc16(out);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFFU));
  out.push_back(static_cast<std::uint8_t>(crc >> 8U));
  return out;
}

// A status: INST 0x55, ERR, params.
inline std::vector<std::uint8_t> status2(std::uint8_t id, std::uint8_t error,
                                         const std::vector<std::uint8_t>& params = {}) {
  std::vector<std::uint8_t> body{error};
  for (const std::uint8_t byte : params) {
    body.push_back(byte);
  }
  return frame2(id, 0x55, body);
}

}  // namespace fidseek::test
