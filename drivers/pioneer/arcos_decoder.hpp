#pragma once
// Incremental ARCOS packet decoder: feed bytes as they arrive, complete packets come out through a
// callback. It never trusts the stream (reference/pioneer-arcos.md, "Framing"):
//   - bytes before an FA FB header are dropped and counted;
//   - N < 3 or N > 204, or a bad checksum, rejects the candidate and resynchronises on the next
//     FA FB *after its first byte*, so a packet that started inside a truncated one is still found;
//   - a body that receives no byte for longer than the stall timeout (default 100 ms) is dropped
//     the same way, with the time passed in by the caller (no clock is read here).
// Every byte in is either delivered in a packet, counted as dropped, or still buffered:
//   bytes_in == bytes_in_packets + dropped_bytes + buffered().
// No heap: the buffer holds one maximal frame (207 bytes).

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/pioneer/arcos_frame.hpp"
#include "drivers/pioneer/arcos_protocol.hpp"

namespace fidseek::drivers::arcos {

struct DecoderCounters {
  std::uint64_t bytes_in = 0;
  std::uint64_t bytes_in_packets = 0;
  std::uint64_t packets = 0;
  std::uint64_t dropped_bytes = 0;
  std::uint64_t bad_lengths = 0;     // candidates with N < 3 or N > 204
  std::uint64_t bad_checksums = 0;   // candidates whose checksum did not match
  std::uint64_t stalled_bodies = 0;  // times a partial frame was dropped for silence
};

class PacketDecoder {
 public:
  static constexpr double kDefaultStallTimeout = 0.1;  // s, reference: "~100 ms"

  explicit PacketDecoder(double stall_timeout_s = kDefaultStallTimeout)
      : stall_timeout_(stall_timeout_s) {}

  // Feeds n bytes received at `now` (s, any monotonic origin). Calls sink(const Packet&) for each
  // complete packet, in order. The Packet reference is valid only during the call.
  template <typename Sink>
  void feed(const std::uint8_t* data, std::size_t n, double now, Sink&& sink) {
    for (std::size_t i = 0; i < n; ++i) {
      if (length_ > 0 && now - last_byte_time_ > stall_timeout_) {
        flush_stalled(sink);
      }
      buffer_[length_++] = data[i];
      ++counters_.bytes_in;
      last_byte_time_ = now;
      while (extract()) {
        sink(static_cast<const Packet&>(packet_));
      }
    }
  }

  // Call when no bytes arrived: drops a body that stalled past the timeout (packets still found
  // inside it are delivered).
  template <typename Sink>
  void expire(double now, Sink&& sink) {
    if (length_ > 0 && now - last_byte_time_ > stall_timeout_) {
      flush_stalled(sink);
    }
  }

  // Forgets a partial frame (e.g. on reconnect); its bytes count as dropped.
  void reset() {
    counters_.dropped_bytes += length_;
    length_ = 0;
  }

  [[nodiscard]] const DecoderCounters& counters() const { return counters_; }
  [[nodiscard]] std::size_t buffered() const { return length_; }

 private:
  template <typename Sink>
  void flush_stalled(Sink& sink) {
    ++counters_.stalled_bodies;
    while (length_ > 0) {
      drop_front(1, true);
      while (extract()) {
        sink(static_cast<const Packet&>(packet_));
      }
    }
  }

  // Takes one complete, valid packet from the front of the buffer into packet_; false when the
  // buffer is empty or holds only the start of a candidate.
  bool extract();
  void drop_front(std::size_t n, bool count_as_dropped);

  double stall_timeout_;
  double last_byte_time_ = 0.0;
  std::array<std::uint8_t, kMaxFrameSize> buffer_{};
  std::size_t length_ = 0;
  Packet packet_{};
  DecoderCounters counters_{};
};

}  // namespace fidseek::drivers::arcos
