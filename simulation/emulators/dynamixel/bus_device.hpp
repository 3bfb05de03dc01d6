#pragma once
// What the Dynamixel bus protocol needs from a device on the bus: an id, a status return level,
// the alarm bits it reports in every status, and access to its control table. The protocol
// (dynamixel_bus.hpp) knows packets; a device (mx_servo.hpp, or later the simulated arm) knows
// registers and physics. MobileSim's EmulatePioneer / RobotInterface split, for Dynamixel.

#include <cstddef>
#include <cstdint>

namespace fidseek::sim::dynamixel {

class BusDevice {
 public:
  virtual ~BusDevice() = default;

  [[nodiscard]] virtual std::uint8_t id() const = 0;
  // 0: answer PING only; 1: PING and READ (BULK_READ included); 2: every instruction.
  [[nodiscard]] virtual std::uint8_t status_return_level() const = 0;
  // Protocol 1.0 status error bits the device reports whatever it is asked (overload, ...).
  [[nodiscard]] virtual std::uint8_t alarm_bits() const = 0;
  // Copies `length` control-table bytes from `address`. Returns error bits for this request
  // (range error for a span outside the table); on error nothing is copied.
  [[nodiscard]] virtual std::uint8_t read(std::uint8_t address, std::size_t length,
                                          std::uint8_t* out) const = 0;
  // Writes `count` bytes at `address`, all or nothing. Returns error bits for this request
  // (range: outside the table, read-only or out-of-range value; angle limit: goal outside the
  // CW/CCW limits).
  [[nodiscard]] virtual std::uint8_t write(std::uint8_t address, const std::uint8_t* data,
                                           std::size_t count) = 0;

 protected:
  BusDevice() = default;
  BusDevice(const BusDevice&) = default;
  BusDevice& operator=(const BusDevice&) = default;
};

}  // namespace fidseek::sim::dynamixel
