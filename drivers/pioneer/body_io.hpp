#pragma once
// Little-endian field access over one ARCOS packet body (reference/pioneer-arcos.md, "Framing":
// integers little-endian; strings of the robot's packets NUL-terminated). The reader checks what
// remains before every read; the writer counts bytes past the end instead of writing them, so the
// caller can report a body that did not fit.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "drivers/pioneer/arcos_protocol.hpp"

namespace fidseek::drivers::arcos {

class BodyReader {
 public:
  BodyReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  [[nodiscard]] std::size_t remaining() const { return size_ - at_; }
  // The caller checks remaining() first.
  [[nodiscard]] std::uint8_t u8() { return data_[at_++]; }
  [[nodiscard]] std::uint16_t u16() {
    const auto v = static_cast<std::uint16_t>(data_[at_] | (data_[at_ + 1] << 8));
    at_ += 2;
    return v;
  }
  [[nodiscard]] std::int16_t s16() { return static_cast<std::int16_t>(u16()); }
  // A NUL-terminated string into `out` (capacity N including the NUL). The last string of a body
  // may end at the body's end without its NUL. False (nothing consumed) when nothing remains or
  // the string does not fit `out`.
  template <std::size_t N>
  [[nodiscard]] bool string(std::array<char, N>& out) {
    if (remaining() == 0) {
      return false;
    }
    std::size_t length = 0;
    while (at_ + length < size_ && data_[at_ + length] != 0) {
      ++length;
    }
    if (length + 1 > N) {
      return false;
    }
    std::memcpy(out.data(), data_ + at_, length);
    out[length] = '\0';
    at_ += length + (at_ + length < size_ ? 1 : 0);
    return true;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

class BodyWriter {
 public:
  explicit BodyWriter(std::array<std::uint8_t, kMaxBodySize>& body) : body_(body) {}
  void u8(std::uint8_t v) {
    if (at_ < body_.size()) {
      body_[at_] = v;
    }
    ++at_;
  }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v & 0xFFu));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void s16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  // The characters up to the first NUL of `text`, then a NUL.
  template <std::size_t N>
  void string(const std::array<char, N>& text) {
    for (std::size_t i = 0; i < N && text[i] != '\0'; ++i) {
      u8(static_cast<std::uint8_t>(text[i]));
    }
    u8(0);
  }
  [[nodiscard]] std::size_t size() const { return at_; }
  [[nodiscard]] bool overflowed() const { return at_ > body_.size(); }

 private:
  std::array<std::uint8_t, kMaxBodySize>& body_;
  std::size_t at_ = 0;
};

}  // namespace fidseek::drivers::arcos
