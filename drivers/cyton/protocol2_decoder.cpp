#include "drivers/cyton/protocol2_decoder.hpp"

namespace fidseek::drivers::dynamixel::protocol2 {

namespace {
constexpr std::uint8_t kHeader[4] = {0xFF, 0xFF, 0xFD, 0x00};
constexpr std::size_t kMinLength = 3;  // INST + CRC
}  // namespace

bool Decoder::push(std::uint8_t byte) {
  if (size_ == buffer_.size()) {
    return false;
  }
  buffer_[size_++] = byte;
  return true;
}

void Decoder::drop_front(std::size_t n) {
  if (n >= size_) {
    size_ = 0;
    return;
  }
  for (std::size_t i = n; i < size_; ++i) {
    buffer_[i - n] = buffer_[i];
  }
  size_ -= n;
}

Decoder::Event Decoder::poll() {
  for (;;) {
    // The header must match byte by byte as far as it has arrived.
    bool header_broken = false;
    for (std::size_t i = 0; i < 4 && i < size_; ++i) {
      if (buffer_[i] != kHeader[i]) {
        header_broken = true;
        break;
      }
    }
    if (header_broken) {
      drop_front(1);
      ++statistics_.discarded_bytes;
      continue;
    }
    if (size_ < kHeaderSize) {
      return Event::kNeedMore;
    }
    const std::uint8_t id = buffer_[4];
    const std::size_t length =
        static_cast<std::size_t>(buffer_[5]) | (static_cast<std::size_t>(buffer_[6]) << 8U);
    if (id == 0xFF || length < kMinLength || length > kMaxLength) {
      drop_front(1);
      ++statistics_.bad_lengths;
      return Event::kBadLength;
    }
    const std::size_t total = kHeaderSize + length;  // <= kMaxPacketSize by the check above
    if (size_ < total) {
      return Event::kNeedMore;
    }
    const std::uint16_t received = static_cast<std::uint16_t>(
        buffer_[total - 2] | (static_cast<unsigned>(buffer_[total - 1]) << 8U));
    if (crc16(buffer_.data(), total - 2) != received) {
      drop_front(1);
      ++statistics_.bad_crcs;
      return Event::kBadCrc;
    }
    packet_.id = id;
    packet_.instruction = buffer_[kHeaderSize];
    packet_.params.clear();
    // The INST byte is never FF, so unstuffing the parameters alone matches the stuffed region.
    const bool unstuffed =
        unstuff(buffer_.data() + kHeaderSize + 1, length - kMinLength, packet_.params);
    drop_front(total);
    if (!unstuffed) {
      packet_.params.clear();
      ++statistics_.bad_stuffing;
      return Event::kBadStuffing;
    }
    ++statistics_.packets;
    return Event::kPacket;
  }
}

}  // namespace fidseek::drivers::dynamixel::protocol2
