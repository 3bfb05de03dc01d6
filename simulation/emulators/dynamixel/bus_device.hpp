#pragma once
// What the Dynamixel bus protocol needs from a device on the bus: an id, a status return level,
// the alarm bits it reports in every status, and access to its control table. The protocol
// (dynamixel_bus.hpp) knows packets; a device (mx_servo.hpp, or later the simulated arm) knows
// registers and physics. MobileSim's EmulatePioneer / RobotInterface split, for Dynamixel.

#include <cstddef>
#include <cstdint>

namespace fidseek::sim::dynamixel {

// Status Return Level (1.0 address 16, 2.0 address 68): which requests get a status.
enum class ReplyKind { kPing, kRead, kOther };
[[nodiscard]] constexpr bool answers_at_level(std::uint8_t level, ReplyKind kind) {
  // 0: PING only; 1: PING and the reads (READ, BULK_READ, SYNC_READ); 2: everything.
  return kind == ReplyKind::kPing || (kind == ReplyKind::kRead && level >= 1) || level >= 2;
}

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
  // FACTORY_RESET: the control table back to the factory defaults, ID 1 unless keep_id, the
  // baud rate register its default unless keep_baud (a pseudo-terminal has no line rate, so the
  // device stays reachable); torque off, the shaft stays where it is.
  virtual void factory_reset(bool keep_id, bool keep_baud) = 0;
  // REBOOT (protocol 2.0): RAM back to its power-on values (torque off, goal = present position),
  // alarms cleared, EEPROM kept.
  virtual void reboot() = 0;

 protected:
  BusDevice() = default;
  BusDevice(const BusDevice&) = default;
  BusDevice& operator=(const BusDevice&) = default;
};

}  // namespace fidseek::sim::dynamixel
