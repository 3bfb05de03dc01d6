#include "drivers/cyton/protocol1_decoder.hpp"

namespace fidseek::drivers::dynamixel::protocol1 {

namespace {
constexpr std::uint8_t kHeaderByte = 0xFF;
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
    // Hunt for FF FF followed by an id that is not FF (a third FF means the header starts later).
    if (size_ >= 1 && buffer_[0] != kHeaderByte) {
      drop_front(1);
      ++statistics_.discarded_bytes;
      continue;
    }
    if (size_ >= 2 && buffer_[1] != kHeaderByte) {
      drop_front(2);
      statistics_.discarded_bytes += 2;
      continue;
    }
    if (size_ >= 3 && buffer_[2] == kHeaderByte) {
      drop_front(1);
      ++statistics_.discarded_bytes;
      continue;
    }
    if (size_ < kHeaderSize) {
      return Event::kNeedMore;
    }
    const std::uint8_t id = buffer_[2];
    const std::uint8_t length = buffer_[3];
    if (length < kMinLength) {
      drop_front(1);
      ++statistics_.bad_lengths;
      return Event::kBadLength;
    }
    // FF FF ID LEN + LEN bytes (code, params, CHK); LEN <= 255 so the frame always fits.
    const std::size_t total = kHeaderSize + length;
    if (size_ < total) {
      return Event::kNeedMore;
    }
    const std::uint8_t code = buffer_[4];
    const std::size_t param_count = length - kMinLength;
    const std::uint8_t* params = buffer_.data() + 5;
    if (checksum(id, length, code, params, param_count) != buffer_[total - 1]) {
      // Drop only the first header byte: a real packet may start inside the rejected frame.
      rejected_id_ = id;
      drop_front(1);
      ++statistics_.bad_checksums;
      return Event::kBadChecksum;
    }
    packet_.id = id;
    packet_.code = code;
    packet_.params.clear();
    for (std::size_t i = 0; i < param_count; ++i) {
      (void)packet_.params.push_back(params[i]);  // param_count <= capacity by construction
    }
    drop_front(total);
    ++statistics_.packets;
    return Event::kPacket;
  }
}

}  // namespace fidseek::drivers::dynamixel::protocol1
