#pragma once
// The bytes a protocol decoder has received but not yet consumed: a fixed-capacity window with
// push at the back and drop at the front. Header-only and heap-free, so pure codecs use it
// without linking the serial transport.

#include <array>
#include <cstddef>
#include <cstdint>

namespace fidseek::drivers {

template <std::size_t Capacity>
class ReceiveWindow {
 public:
  // False when the window is full (the byte is not stored).
  [[nodiscard]] bool push(std::uint8_t byte) {
    if (size_ == Capacity) {
      return false;
    }
    bytes_[size_++] = byte;
    return true;
  }
  // Drops the first n bytes (all of them if n >= size()).
  void drop_front(std::size_t n) {
    if (n >= size_) {
      size_ = 0;
      return;
    }
    for (std::size_t i = n; i < size_; ++i) {
      bytes_[i - n] = bytes_[i];
    }
    size_ -= n;
  }
  void clear() { size_ = 0; }

  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] std::uint8_t operator[](std::size_t i) const { return bytes_[i]; }
  [[nodiscard]] const std::uint8_t* data() const { return bytes_.data(); }

 private:
  std::array<std::uint8_t, Capacity> bytes_{};
  std::size_t size_ = 0;
};

}  // namespace fidseek::drivers
