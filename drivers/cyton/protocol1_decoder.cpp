#include "drivers/cyton/protocol1_decoder.hpp"

namespace fidseek::drivers::dynamixel::protocol1 {

namespace {
constexpr std::uint8_t kHeaderByte = 0xFF;
}  // namespace

Decoder::Event Decoder::poll() {
  for (;;) {
    // Hunt for FF FF followed by an id that is not FF (a third FF means the header starts later).
    if (window_.size() >= 1 && window_[0] != kHeaderByte) {
      window_.drop_front(1);
      ++statistics_.discarded_bytes;
      continue;
    }
    if (window_.size() >= 2 && window_[1] != kHeaderByte) {
      window_.drop_front(2);
      statistics_.discarded_bytes += 2;
      continue;
    }
    if (window_.size() >= 3 && window_[2] == kHeaderByte) {
      window_.drop_front(1);
      ++statistics_.discarded_bytes;
      continue;
    }
    if (window_.size() < kHeaderSize) {
      return Event::kNeedMore;
    }
    const std::uint8_t id = window_[2];
    const std::uint8_t length = window_[3];
    if (length < kMinLength) {
      window_.drop_front(1);
      ++statistics_.bad_lengths;
      return Event::kBadLength;
    }
    // FF FF ID LEN + LEN bytes (code, params, CHK); LEN <= 255 so the frame always fits.
    const std::size_t total = kHeaderSize + length;
    if (window_.size() < total) {
      return Event::kNeedMore;
    }
    const std::uint8_t code = window_[4];
    const std::size_t param_count = length - kMinLength;
    const std::uint8_t* params = window_.data() + 5;
    if (checksum(id, length, code, params, param_count) != window_[total - 1]) {
      // Drop only the first header byte: a real packet may start inside the rejected frame.
      rejected_id_ = id;
      window_.drop_front(1);
      ++statistics_.bad_checksums;
      return Event::kBadChecksum;
    }
    packet_.id = id;
    packet_.code = code;
    packet_.params.clear();
    for (std::size_t i = 0; i < param_count; ++i) {
      (void)packet_.params.push_back(params[i]);  // param_count <= capacity by construction
    }
    window_.drop_front(total);
    ++statistics_.packets;
    return Event::kPacket;
  }
}

}  // namespace fidseek::drivers::dynamixel::protocol1
