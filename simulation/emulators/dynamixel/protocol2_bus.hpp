#pragma once
// The Dynamixel protocol 2.0 bus as MX(2.0) servos see it, the twin of dynamixel_bus.hpp over
// the same BusDevices, each seen through the MX(2.0) control table (mx2_registers.hpp). Pure (no
// I/O, no clock, no heap after attach). Behaviour follows the ROBOTIS e-manual, protocol 2.0:
//   - PING answers model number (u16) and firmware version (u8); a broadcast PING is answered
//     by every servo, in id order;
//   - READ / WRITE (address u16, length u16 / data), errors as numbers in the status's ERR byte
//     (mx2_registers.hpp), bit 7 (alert) set while the servo has a hardware error;
//   - REG_WRITE stores one write per servo (a newer one replaces it) and sets Registered
//     Instruction (69); ACTION applies the stored writes (all when broadcast) and clears it; an
//     ACTION to a servo with nothing registered is an instruction error;
//   - SYNC_WRITE, SYNC_READ (0x82) and BULK_READ (0x92, [id, address u16, length u16] per
//     servo) are broadcast; the read servos answer in list order, and a servo that does not
//     answer stops the ones listed after it (each waits for the status before its own);
//   - FACTORY_RESET takes one parameter: 0xFF all (ID 1), 0x01 all but the ID, 0x02 all but ID
//     and baud rate; answered, then done. Broadcast with 0xFF is ignored, as MX firmware from v42
//     does; broadcast 0x01 / 0x02 resets every servo silently. Any other parameter: data range;
//   - REBOOT is answered, then reloads RAM (torque off, goal = present) and clears the alarms;
//   - status return level 0 answers PING only, 1 also the reads, 2 everything; a malformed
//     instruction (wrong parameter count) gets an instruction error, a frame with a bad CRC is
//     dropped and counted (the id in it cannot be trusted).

#include <array>
#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "drivers/cyton/protocol2_codec.hpp"
#include "drivers/cyton/protocol2_decoder.hpp"
#include "simulation/emulators/dynamixel/dynamixel_bus.hpp"
#include "simulation/emulators/dynamixel/mx2_registers.hpp"

namespace fidseek::sim::dynamixel {

class Protocol2Bus {
 public:
  using ReplyBytes = DynamixelBus::ReplyBytes;
  using Statistics = DynamixelBus::Statistics;  // bad_checksums counts bad CRCs

  // Adds a device (not owned; it must outlive the bus). False when the bus is full.
  [[nodiscard]] bool attach(BusDevice& device);

  // Feeds bytes from the host; appends every reply, in bus order, to `replies`.
  void receive(const std::uint8_t* data, std::size_t n, ReplyBytes& replies);

  [[nodiscard]] const Statistics& statistics() const { return statistics_; }

 private:
  using Packet = drivers::dynamixel::protocol2::Packet;
  struct Registered {
    std::uint16_t address = 0;
    std::array<std::uint8_t, drivers::dynamixel::protocol2::kMaxParameters> data{};
    std::size_t count = 0;
    bool held = false;
  };

  void handle(const Packet& request, ReplyBytes& replies);
  void handle_read(const Packet& request, ReplyBytes& replies);
  void handle_write(const Packet& request, ReplyBytes& replies);
  void handle_action(const Packet& request, ReplyBytes& replies);
  void handle_factory_reset(const Packet& request, ReplyBytes& replies);
  void handle_sync_write(const Packet& request);
  void handle_group_read(const Packet& request, ReplyBytes& replies);
  // Index of the servo with this id, or kMaxDevices.
  [[nodiscard]] std::size_t find(std::uint8_t id) const;
  std::uint8_t apply_registered(std::size_t index);
  void reply(std::size_t index, std::uint8_t error, const std::uint8_t* params, std::size_t count,
             ReplyBytes& replies);

  static constexpr std::size_t kMaxDevices = DynamixelBus::kMaxDevices;
  std::array<Mx2Registers, kMaxDevices> servos_{};
  std::array<Registered, kMaxDevices> registered_{};
  std::size_t count_ = 0;
  drivers::dynamixel::protocol2::Decoder decoder_;
  drivers::dynamixel::protocol2::PacketBytes encoded_;
  Statistics statistics_;
};

}  // namespace fidseek::sim::dynamixel
