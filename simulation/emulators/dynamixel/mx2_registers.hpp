#pragma once
// The MX(2.0) control table (drivers/cyton/mx2_control_table.hpp: ROBOTIS e-manual MX-28(2.0)
// / MX-64(2.0) / MX-106(2.0) "Control Table") over a BusDevice that models the servo with the
// protocol 1.0 table (MxServo, WorldJointServo). What the servo does lives once, in the device;
// this class only renames and re-scales it:
//
//   2.0 register (address, bytes)             device register (1.0 address)
//   Model Number 0 (2)                        Model Number 0: MX-28 29 -> 30, MX-64 310 -> 311,
//                                             MX-106 320 -> 321
//   ID 7, Return Delay 9, Temperature Limit   3, 5, 11
//   31, Torque Enable 64, LED 65, Status
//   Return Level 68
//   Max / Min Position Limit 48 / 52 (4)      CCW / CW Angle Limit 8 / 6 (2)
//   Hardware Error Status 70                  the device's alarm bits (same bit numbers: 0 input
//                                             voltage, 2 overheating, 5 overload)
//   Profile Velocity 112 (4, 0.229 rpm)       Moving Speed 32 (2, 0.114 rpm; 0 = no limit both)
//   Goal Position 116 (4)                     Goal Position 30 (2)
//   Moving 122, Present Position 132 (4)      46, 36
//   Present Velocity 128 (4, signed)          Present Speed 38 (bit 10 = direction)
//   Present Load 126 (2, signed, 0.1 %)       Present Load 40 (bit 10 = direction); MX-64/106
//                                             (2.0) name 126 Present Current: reported in 0.1 %
//                                             load here too (assumed, not the 3.36 mA unit)
//   Present Input Voltage 144 (2), Present    42, 43
//   Temperature 146
//
// Every other register is held here with its e-manual initial value and range (written values
// are kept and read back, without behaviour: only position control, Operating Mode 3, is
// modelled, so Operating Mode accepts 3 only). Errors follow the e-manual's protocol 2.0 status
// error numbers: an undefined or read-only address is an access error, as is an EEPROM write
// (addresses < 64) with the torque on; a write that covers part of a register is a data length
// error; a value outside the register's range a data range error; a Goal Position outside the
// Min/Max Position Limit or a Profile Velocity above the Velocity Limit a data limit error.
// Writes are all or nothing. Firmware Version reads 45 (assumed: a 2.0 firmware from v42 on).
// No heap.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/cyton/mx2_control_table.hpp"
#include "simulation/emulators/dynamixel/bus_device.hpp"

namespace fidseek::sim::dynamixel {

class Mx2Registers {
 public:
  static constexpr std::uint8_t kFirmwareVersion = 45;

  Mx2Registers() = default;
  explicit Mx2Registers(BusDevice& device);

  [[nodiscard]] std::uint8_t id() const { return device_->id(); }
  [[nodiscard]] std::uint8_t status_return_level() const { return device_->status_return_level(); }
  // Bit 7 (alert) of every status while the Hardware Error Status is not 0.
  [[nodiscard]] bool alert() const { return device_->alarm_bits() != 0; }
  [[nodiscard]] std::uint16_t model_number() const;

  // Protocol 2.0 error number (0 when done); `out` is filled only on success.
  [[nodiscard]] std::uint8_t read(std::uint16_t address, std::size_t length,
                                  std::uint8_t* out) const;
  [[nodiscard]] std::uint8_t write(std::uint16_t address, const std::uint8_t* data,
                                   std::size_t count);
  // FACTORY_RESET with its parameter (mx2::factory_reset); false (nothing done) for another one.
  [[nodiscard]] bool factory_reset(std::uint8_t mode);
  void reboot();
  // Registered Instruction (69): REG_WRITE holds a write for this servo (set by the bus).
  void set_registered(bool registered) { registered_ = registered; }

 private:
  using Table = std::array<std::uint8_t, drivers::dynamixel::mx2::address::kTableSize>;
  void load_defaults(bool keep_baud);
  void load_ram_defaults();
  // This table's bytes with the device's registers translated into it.
  void image(Table& out) const;

  BusDevice* device_ = nullptr;
  Table own_{};
  bool registered_ = false;
};

}  // namespace fidseek::sim::dynamixel
