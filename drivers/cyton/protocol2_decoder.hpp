#pragma once
// Incremental protocol 2.0 packet decoder, the twin of protocol1::Decoder: bytes in with push(),
// events out with poll() until kNeedMore. Hunts for FF FF FD 00, checks LEN against the capacity,
// checks the CRC over the stuffed frame, then unstuffs INST..parameters. A bad frame is dropped
// one byte at a time so a real packet inside it is still found. No heap, no out-of-bounds reads.

#include <array>
#include <cstddef>
#include <cstdint>
#include "drivers/serial/receive_window.hpp"

#include "drivers/cyton/protocol2_codec.hpp"

namespace fidseek::drivers::dynamixel::protocol2 {

class Decoder {
 public:
  enum class Event {
    kNeedMore,
    kPacket,       // packet() holds an unstuffed packet with a good CRC
    kBadCrc,       // a complete frame failed its CRC
    kBadLength,    // LEN below 3 or above the capacity
    kBadStuffing,  // CRC good but an FF FF FD without its stuffed FD (or too many parameters)
  };

  struct Statistics {
    std::size_t packets = 0;
    std::size_t bad_crcs = 0;
    std::size_t bad_lengths = 0;
    std::size_t bad_stuffing = 0;
    std::size_t bad_stuffing_bytes = 0;  // the whole frames dropped for bad stuffing
    std::size_t discarded_bytes = 0;
  };

  [[nodiscard]] bool push(std::uint8_t byte) { return window_.push(byte); }
  [[nodiscard]] Event poll();
  void reset() { window_.clear(); }

  [[nodiscard]] const Packet& packet() const { return packet_; }
  [[nodiscard]] const Statistics& statistics() const { return statistics_; }
  [[nodiscard]] std::size_t buffered() const { return window_.size(); }

 private:
  ReceiveWindow<kMaxPacketSize> window_;
  Packet packet_;
  Statistics statistics_;
};

}  // namespace fidseek::drivers::dynamixel::protocol2
