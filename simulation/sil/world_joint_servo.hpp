#pragma once
// One Cyton joint servo on the emulated bus whose motion is the world's: the control table
// (ranges, read-only areas, angle limits, EEPROM lock) is an MxServo's, never advanced by its own
// motion model; Present Position (36), Present Speed (38) and Moving (46) come from the world's
// joint through the firmware's calibration (servo_calibration.hpp). The Moving flag is the
// world joint's velocity being non-zero. A write that touches Goal Position, Moving Speed or
// Torque Enable marks the joint's command as changed, for WorldArmDevices to pass on. No heap.

#include <cstddef>
#include <cstdint>

#include "simulation/emulators/dynamixel/bus_device.hpp"
#include "simulation/emulators/dynamixel/mx_servo.hpp"
#include "simulation/sil/servo_calibration.hpp"

namespace fidseek::sim::sil {

class WorldJointServo final : public dynamixel::BusDevice {
 public:
  // `model`: the Model Number it reports (MX-28 29, MX-64 310, MX-106 320).
  WorldJointServo(std::uint8_t id, const drivers::cyton::JointCalibration& calibration,
                  double initial_angle_rad, std::uint16_t model = 29);

  [[nodiscard]] std::uint8_t id() const override { return registers_.id(); }
  [[nodiscard]] std::uint8_t status_return_level() const override {
    return registers_.status_return_level();
  }
  [[nodiscard]] std::uint8_t alarm_bits() const override { return registers_.alarm_bits(); }
  [[nodiscard]] std::uint8_t read(std::uint8_t address, std::size_t length,
                                  std::uint8_t* out) const override;
  [[nodiscard]] std::uint8_t write(std::uint8_t address, const std::uint8_t* data,
                                   std::size_t count) override;
  // The registers' reset, then Goal Position = the world's present tick (torque is off: the
  // world's joint holds); both mark the command as changed.
  void factory_reset(bool keep_id, bool keep_baud) override;
  void reboot() override;

  // The world joint now (rad, rad/s).
  void set_present(double angle_rad, double velocity_rad_s);

  // What the host commands, in world units: goal angle (rad) and speed limit (rad/s, 0 while
  // the torque is off, which the world's arm reads as "hold").
  [[nodiscard]] double goal_rad() const;
  [[nodiscard]] double speed_limit_rad_s() const;
  // True once after a write that changed the command.
  [[nodiscard]] bool take_command_changed();

  [[nodiscard]] std::uint16_t present_tick() const { return present_tick_; }

 private:
  void hold_present();

  drivers::cyton::JointCalibration calibration_;
  dynamixel::MxServo registers_;
  std::uint16_t present_tick_ = 0;
  std::uint16_t present_speed_ = 0;
  std::uint8_t moving_ = 0;
  bool command_changed_ = false;
};

}  // namespace fidseek::sim::sil
