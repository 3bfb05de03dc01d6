#include "drivers/pioneer/arcos_decoder.hpp"

#include <cstring>

#include "drivers/pioneer/arcos_checksum.hpp"

namespace fidseek::drivers::arcos {

void PacketDecoder::drop_front(std::size_t n, bool count_as_dropped) {
  if (n == 0) {
    return;
  }
  if (n > length_) {
    n = length_;
  }
  std::memmove(buffer_.data(), buffer_.data() + n, length_ - n);
  length_ -= n;
  if (count_as_dropped) {
    counters_.dropped_bytes += n;
  }
}

bool PacketDecoder::extract() {
  for (;;) {
    // Skip to the next FA FB (a lone FA at the end may still become a header).
    std::size_t skip = 0;
    while (skip < length_ &&
           !(buffer_[skip] == kHeader0 && (skip + 1 == length_ || buffer_[skip + 1] == kHeader1))) {
      ++skip;
    }
    drop_front(skip, true);
    if (length_ < 3) {
      return false;
    }
    const std::size_t n = buffer_[2];
    if (n < kMinLengthByte || n > kMaxLengthByte) {
      ++counters_.bad_lengths;
      drop_front(1, true);
      continue;
    }
    if (length_ < 3 + n) {
      return false;
    }
    const std::size_t body_size = n - 2;
    const std::uint16_t expected = checksum(buffer_.data() + 3, body_size);
    const std::uint16_t received =
        static_cast<std::uint16_t>((buffer_[3 + body_size] << 8) | buffer_[4 + body_size]);
    if (expected != received) {
      ++counters_.bad_checksums;
      drop_front(1, true);
      continue;
    }
    std::memcpy(packet_.body.data(), buffer_.data() + 3, body_size);
    packet_.size = body_size;
    ++counters_.packets;
    counters_.bytes_in_packets += 3 + n;
    drop_front(3 + n, false);
    return true;
  }
}

}  // namespace fidseek::drivers::arcos
