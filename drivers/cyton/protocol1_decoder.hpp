#pragma once
// Incremental protocol 1.0 packet decoder for a byte stream that may hold garbage, cut packets
// and corrupted bytes. Bytes go in one at a time (push); poll() then yields events until it says
// kNeedMore. A frame that fails its checksum or has an impossible LEN is dropped one byte at a
// time, so a real packet starting inside it is still found. Every index is checked against the
// bytes actually held: no input can make it read out of bounds. No heap.
//
//   for (byte : input) { (void)decoder.push(byte);
//                        while ((e = decoder.poll()) != Event::kNeedMore) { ... } }
//
// The same framing carries requests (code = instruction) and status packets (code = error), so
// one decoder serves the client (status) and the emulator (requests).

#include <array>
#include <cstddef>
#include <cstdint>
#include "drivers/serial/receive_window.hpp"

#include "drivers/cyton/protocol1_codec.hpp"

namespace fidseek::drivers::dynamixel::protocol1 {

class Decoder {
 public:
  enum class Event {
    kNeedMore,     // nothing more until more bytes arrive
    kPacket,       // packet() holds a packet with a good checksum
    kBadChecksum,  // a complete frame failed its checksum (rejected_id() names its id byte)
    kBadLength,    // a header with a LEN below 2: dropped
  };

  struct Statistics {
    std::size_t packets = 0;
    std::size_t bad_checksums = 0;
    std::size_t bad_lengths = 0;
    std::size_t discarded_bytes = 0;  // bytes dropped while hunting for a header
  };

  // Appends one byte. Returns false (and drops the byte) only when poll() was not called since
  // the buffer filled up, which the loop above never lets happen.
  [[nodiscard]] bool push(std::uint8_t byte) { return window_.push(byte); }
  // Parses what is buffered; returns the next event.
  [[nodiscard]] Event poll();
  // Drops everything buffered (e.g. before a new transaction); statistics are kept.
  void reset() { window_.clear(); }

  [[nodiscard]] const Packet& packet() const { return packet_; }
  [[nodiscard]] std::uint8_t rejected_id() const { return rejected_id_; }
  [[nodiscard]] const Statistics& statistics() const { return statistics_; }
  [[nodiscard]] std::size_t buffered() const { return window_.size(); }

 private:
  ReceiveWindow<kMaxPacketSize> window_;
  Packet packet_;
  std::uint8_t rejected_id_ = 0;
  Statistics statistics_;
};

}  // namespace fidseek::drivers::dynamixel::protocol1
