#pragma once
// The Dynamixel protocol 1.0 bus as the servos see it: request bytes in, status bytes out, over a
// set of BusDevices. Pure (no I/O, no clock, no heap after attach): the emulator puts it on a
// pseudo-terminal, a test can drive it directly. Behaviour follows the ROBOTIS e-manual:
//   - a broadcast (id 0xFE) gets no reply, except BULK_READ whose servos answer in list order;
//   - BULK_READ stops at the first listed servo that does not answer (each servo waits for the
//     status of the one listed before it);
//   - status return level 0 answers PING only, 1 also READ / BULK_READ, 2 everything;
//   - a frame with a bad checksum addressed to a present servo is answered with the checksum bit
//     (level 2), an unknown or malformed instruction with the instruction bit.
// REG_WRITE / ACTION / FACTORY_RESET / REBOOT are answered with the instruction bit (not modelled).

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "drivers/cyton/protocol1_codec.hpp"
#include "drivers/cyton/protocol1_decoder.hpp"
#include "simulation/emulators/dynamixel/bus_device.hpp"

namespace fidseek::sim::dynamixel {

class DynamixelBus {
 public:
  static constexpr std::size_t kMaxDevices = 32;
  static constexpr std::size_t kMaxReplyBytes = 4096;
  using ReplyBytes = FixedVector<std::uint8_t, kMaxReplyBytes>;

  struct Statistics {
    std::size_t requests = 0;
    std::size_t replies = 0;
    std::size_t bad_checksums = 0;
    std::size_t dropped_replies = 0;  // replies that did not fit in the caller's buffer
  };

  // Adds a device (not owned; it must outlive the bus). False when the bus is full.
  [[nodiscard]] bool attach(BusDevice& device);

  // Feeds bytes from the host; appends every reply, in bus order, to `replies`.
  void receive(const std::uint8_t* data, std::size_t n, ReplyBytes& replies);

  [[nodiscard]] const Statistics& statistics() const { return statistics_; }

 private:
  void handle(const drivers::dynamixel::protocol1::Packet& request, ReplyBytes& replies);
  [[nodiscard]] BusDevice* find(std::uint8_t id);
  void reply(const BusDevice& device, std::uint8_t error, const std::uint8_t* params,
             std::size_t count, ReplyBytes& replies);

  FixedVector<BusDevice*, kMaxDevices> devices_;
  drivers::dynamixel::protocol1::Decoder decoder_;
  drivers::dynamixel::protocol1::PacketBytes encoded_;
  Statistics statistics_;
};

}  // namespace fidseek::sim::dynamixel
