#pragma once
// One MX-series servo (MX-28 / MX-64 / MX-106, protocol 1.0 firmware) as a BusDevice: the control
// table of reference/cyton-dynamixel.md with e-manual defaults, value ranges and read-only areas,
// and a first-order motion model advanced by the emulator loop: with torque on, the position runs
// toward Goal Position at Moving Speed (0 = the model's no-load speed), without acceleration.
// Injected faults set their status bit; those in Alarm Shutdown (default overload + overheating)
// turn torque off and keep it off until cleared, as a real MX does. FACTORY_RESET reloads the
// e-manual defaults (ID 1, baud rate 34 = 57600, return delay 250, torque off); REBOOT reloads
// the RAM area (24..73) and clears the alarms. No heap.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/cyton/mx_control_table.hpp"
#include "simulation/emulators/dynamixel/bus_device.hpp"

namespace fidseek::sim::dynamixel {

struct MxServoConfig {
  std::uint8_t id = 1;
  std::uint16_t model = drivers::dynamixel::mx::model::kMx28;
  std::uint16_t initial_position = 2048;  // ticks
  // No-load speed (rad/s); 0 takes the model's (reference: MX-28 ~5.8, MX-64 ~6.6 rad/s).
  double no_load_speed_rad_s = 0.0;
};

enum class MxFault { kOverload, kOverheating, kInputVoltage };

class MxServo final : public BusDevice {
 public:
  explicit MxServo(const MxServoConfig& config);

  [[nodiscard]] std::uint8_t id() const override;
  [[nodiscard]] std::uint8_t status_return_level() const override;
  [[nodiscard]] std::uint8_t alarm_bits() const override { return alarms_; }
  [[nodiscard]] std::uint8_t read(std::uint8_t address, std::size_t length,
                                  std::uint8_t* out) const override;
  [[nodiscard]] std::uint8_t write(std::uint8_t address, const std::uint8_t* data,
                                   std::size_t count) override;
  void factory_reset(bool keep_id, bool keep_baud) override;
  void reboot() override;

  // Moves dt seconds forward and refreshes the present-value registers.
  void advance(double dt_s);

  void inject_fault(MxFault fault);
  void clear_faults();
  // Load the joint carries, as a fraction of maximum torque (signed, positive = CCW).
  void set_external_load(double fraction);

  [[nodiscard]] double position_ticks() const { return position_ticks_; }
  [[nodiscard]] std::uint16_t register16(std::uint8_t address) const;
  [[nodiscard]] std::uint8_t register8(std::uint8_t address) const { return table_[address]; }
  [[nodiscard]] bool torque_enabled() const;
  [[nodiscard]] double no_load_speed_rad_s() const { return no_load_speed_rad_s_; }

 private:
  using Table = std::array<std::uint8_t, drivers::dynamixel::mx::address::kTableSize>;
  // e-manual defaults with this id and baud rate register; Goal Position = the present tick.
  void load_defaults(std::uint8_t id, std::uint8_t baud);
  void load_ram_defaults();
  void refresh_present(double velocity_ticks_s);
  void apply_shutdown();

  std::uint16_t model_ = 0;
  Table table_{};
  double position_ticks_ = 0.0;
  double external_load_ = 0.0;
  double no_load_speed_rad_s_ = 0.0;
  std::uint8_t alarms_ = 0;
};

}  // namespace fidseek::sim::dynamixel
