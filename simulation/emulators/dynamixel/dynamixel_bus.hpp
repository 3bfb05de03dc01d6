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
//   - REG_WRITE stores a write per servo (one each; a newer one replaces it) without applying it;
//     ACTION applies the stored writes, all of them when broadcast (the usual way to start
//     several servos together) or the addressed servo's, and forgets them (e-manual, protocol
//     1.0 "Reg Write" / "Action"). REG_WRITE is answered like WRITE; the Registered register
//     (address 44) is not modelled.
//   - FACTORY_RESET (0x06, no parameters) reloads the addressed servo's factory defaults (ID 1,
//     baud rate register 34 = 57600) and is answered from the id it had (e-manual protocol 1.0
//     "Reset": the status of id 0 is FF FF 00 02 00 FD); broadcast resets every servo, silently.
//     A pseudo-terminal has no line rate, so a reset servo stays reachable, at id 1.
// REBOOT is not a protocol 1.0 instruction of the MX firmware: answered with the instruction bit.

#include <array>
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
  // REG_WRITE's stored writes.
  struct Registered {
    BusDevice* device = nullptr;
    std::uint8_t address = 0;
    std::array<std::uint8_t, drivers::dynamixel::protocol1::kMaxParameters> data{};
    std::size_t count = 0;
  };
  void register_write(BusDevice& device, const drivers::dynamixel::protocol1::WriteRequest& w);
  // Applies and forgets the stored writes of `only` (null: all); the error bits of the last one.
  std::uint8_t apply_registered(const BusDevice* only);
  void reply(const BusDevice& device, std::uint8_t error, const std::uint8_t* params,
             std::size_t count, ReplyBytes& replies);

  FixedVector<BusDevice*, kMaxDevices> devices_;
  FixedVector<Registered, kMaxDevices> registered_;
  drivers::dynamixel::protocol1::Decoder decoder_;
  drivers::dynamixel::protocol1::PacketBytes encoded_;
  Statistics statistics_;
};

}  // namespace fidseek::sim::dynamixel
