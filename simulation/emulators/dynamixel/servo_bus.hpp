#pragma once
// The Dynamixel bus in the protocol the servos' firmware speaks: 1.0 (dynamixel_bus.hpp) or 2.0
// (protocol2_bus.hpp), over the same devices. A real bus is one or the other: the protocol is
// the servos' firmware, not a setting the host can change (reference/cyton-dynamixel.md), so it
// is fixed at construction. No heap after attach.

#include <cstddef>
#include <cstdint>

#include "simulation/emulators/dynamixel/dynamixel_bus.hpp"
#include "simulation/emulators/dynamixel/protocol2_bus.hpp"

namespace fidseek::sim::dynamixel {

class ServoBus {
 public:
  using ReplyBytes = DynamixelBus::ReplyBytes;
  using Statistics = DynamixelBus::Statistics;

  // `protocol` 1 or 2; throws std::invalid_argument otherwise (start-up).
  explicit ServoBus(int protocol = 1);

  [[nodiscard]] bool attach(BusDevice& device);
  void receive(const std::uint8_t* data, std::size_t n, ReplyBytes& replies);
  [[nodiscard]] const Statistics& statistics() const;
  [[nodiscard]] int protocol() const { return protocol_; }

 private:
  int protocol_;
  DynamixelBus protocol1_;
  Protocol2Bus protocol2_;
};

}  // namespace fidseek::sim::dynamixel
