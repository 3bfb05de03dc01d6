#include "drivers/cyton/protocol2_decoder.hpp"

namespace fidseek::drivers::dynamixel::protocol2 {

namespace {
constexpr std::uint8_t kHeader[4] = {0xFF, 0xFF, 0xFD, 0x00};
constexpr std::size_t kMinLength = 3;  // INST + CRC
}  // namespace

Decoder::Event Decoder::poll() {
  for (;;) {
    // The header must match byte by byte as far as it has arrived.
    bool header_broken = false;
    for (std::size_t i = 0; i < 4 && i < window_.size(); ++i) {
      if (window_[i] != kHeader[i]) {
        header_broken = true;
        break;
      }
    }
    if (header_broken) {
      window_.drop_front(1);
      ++statistics_.discarded_bytes;
      continue;
    }
    if (window_.size() < kHeaderSize) {
      return Event::kNeedMore;
    }
    const std::uint8_t id = window_[4];
    const std::size_t length =
        static_cast<std::size_t>(window_[5]) | (static_cast<std::size_t>(window_[6]) << 8U);
    if (id == 0xFF || length < kMinLength || length > kMaxLength) {
      window_.drop_front(1);
      ++statistics_.bad_lengths;
      return Event::kBadLength;
    }
    const std::size_t total = kHeaderSize + length;  // <= kMaxPacketSize by the check above
    if (window_.size() < total) {
      return Event::kNeedMore;
    }
    const std::uint16_t received = static_cast<std::uint16_t>(
        window_[total - 2] | (static_cast<unsigned>(window_[total - 1]) << 8U));
    if (crc16(window_.data(), total - 2) != received) {
      window_.drop_front(1);
      ++statistics_.bad_crcs;
      return Event::kBadCrc;
    }
    packet_.id = id;
    // Stuffing covers INST..last parameter (reference/cyton-dynamixel.md), so an INST of FF can
    // begin an FF FF FD: unstuff the region as one, then split off INST.
    FixedVector<std::uint8_t, kMaxParameters + 1> region;
    const bool unstuffed = unstuff(window_.data() + kHeaderSize, length - 2, region);
    window_.drop_front(total);
    packet_.instruction = unstuffed ? region[0] : 0;
    packet_.params.clear();
    for (std::size_t i = 1; unstuffed && i < region.size(); ++i) {
      (void)packet_.params.push_back(region[i]);  // fits: region holds at most kMaxParameters + 1
    }
    if (!unstuffed) {
      packet_.params.clear();
      ++statistics_.bad_stuffing;
      statistics_.bad_stuffing_bytes += total;
      return Event::kBadStuffing;
    }
    ++statistics_.packets;
    return Event::kPacket;
  }
}

}  // namespace fidseek::drivers::dynamixel::protocol2
