#pragma once
// Byte stuffing of protocol 2.0 (reference/cyton-dynamixel.md: inside INST..last parameter each
// FF FF FD gets an extra FD). Included by protocol2_codec.hpp.

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"

namespace fidseek::drivers::dynamixel::protocol2 {

// Appends the stuffed form of data[0..n) to out. The pattern is looked for in the unstuffed
// input only, so a stuffed FD never starts a new pattern (a pattern starts with FF).
template <std::size_t N>
bool stuff(const std::uint8_t* data, std::size_t n, FixedVector<std::uint8_t, N>& out) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.push_back(data[i])) {
      return false;
    }
    if (i >= 2 && data[i - 2] == 0xFF && data[i - 1] == 0xFF && data[i] == 0xFD) {
      if (!out.push_back(0xFD)) {
        return false;
      }
    }
  }
  return true;
}

// Removes stuffing: every FF FF FD must be followed by the extra FD, which is dropped. Returns
// false on an unstuffed FF FF FD (a corrupted frame) or when out is full.
template <std::size_t N>
bool unstuff(const std::uint8_t* data, std::size_t n, FixedVector<std::uint8_t, N>& out) {
  std::size_t i = 0;
  // Last three bytes written since the last dropped FD (so a dropped FD is never matched twice).
  std::uint8_t last[3] = {0, 0, 0};
  std::size_t run = 0;
  while (i < n) {
    const std::uint8_t byte = data[i++];
    if (!out.push_back(byte)) {
      return false;
    }
    last[0] = last[1];
    last[1] = last[2];
    last[2] = byte;
    run = run < 3 ? run + 1 : 3;
    if (run == 3 && last[0] == 0xFF && last[1] == 0xFF && last[2] == 0xFD) {
      if (i >= n || data[i] != 0xFD) {
        return false;
      }
      ++i;  // the stuffed FD
      run = 0;
    }
  }
  return true;
}

}  // namespace fidseek::drivers::dynamixel::protocol2
