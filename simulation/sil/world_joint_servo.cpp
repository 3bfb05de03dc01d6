#include "simulation/sil/world_joint_servo.hpp"

#include "drivers/cyton/mx_control_table.hpp"
#include "drivers/cyton/mx_units.hpp"

namespace fidseek::sim::sil {

namespace mx = drivers::dynamixel::mx;
namespace addr = drivers::dynamixel::mx::address;

namespace {

dynamixel::MxServoConfig registers_config(std::uint8_t id, std::uint16_t initial_tick,
                                          std::uint16_t model) {
  dynamixel::MxServoConfig config;
  config.id = id;
  config.model = model;
  config.initial_position = initial_tick;
  return config;
}

// Copies `value` into the part of out[0 .. length) that mirrors register `reg` (1 or 2 bytes).
void overlay(std::uint8_t address, std::size_t length, std::uint8_t* out, std::uint8_t reg,
             const std::uint8_t* value, std::size_t width) {
  for (std::size_t k = 0; k < width; ++k) {
    const std::size_t a = reg + k;
    if (a >= address && a < address + length) {
      out[a - address] = value[k];
    }
  }
}

bool touches(std::uint8_t address, std::size_t count, std::uint8_t reg, std::size_t width) {
  return address < reg + width && address + count > reg;
}

}  // namespace

WorldJointServo::WorldJointServo(std::uint8_t id,
                                 const drivers::cyton::JointCalibration& calibration,
                                 double initial_angle_rad, std::uint16_t model)
    : calibration_(calibration),
      registers_(
          registers_config(id, present_tick_from_radians(calibration, initial_angle_rad), model)) {
  set_present(initial_angle_rad, 0.0);
}

std::uint8_t WorldJointServo::read(std::uint8_t address, std::size_t length,
                                   std::uint8_t* out) const {
  const std::uint8_t error = registers_.read(address, length, out);
  if (error != 0) {
    return error;
  }
  std::uint8_t bytes[2] = {0, 0};
  mx::write_u16(present_tick_, bytes);
  overlay(address, length, out, addr::kPresentPosition, bytes, 2);
  mx::write_u16(present_speed_, bytes);
  overlay(address, length, out, addr::kPresentSpeed, bytes, 2);
  overlay(address, length, out, addr::kMoving, &moving_, 1);
  return 0;
}

std::uint8_t WorldJointServo::write(std::uint8_t address, const std::uint8_t* data,
                                    std::size_t count) {
  const std::uint8_t error = registers_.write(address, data, count);
  if (error == 0 && (touches(address, count, addr::kGoalPosition, 2) ||
                     touches(address, count, addr::kMovingSpeed, 2) ||
                     touches(address, count, addr::kTorqueEnable, 1))) {
    command_changed_ = true;
  }
  return error;
}

void WorldJointServo::factory_reset(bool keep_id, bool keep_baud) {
  registers_.factory_reset(keep_id, keep_baud);
  hold_present();
}

void WorldJointServo::reboot() {
  registers_.reboot();
  hold_present();
}

void WorldJointServo::hold_present() {
  std::uint8_t bytes[2] = {0, 0};
  mx::write_u16(present_tick_, bytes);
  (void)registers_.write(addr::kGoalPosition, bytes, 2);  // in range: 0..4095, no limits set
  command_changed_ = true;
}

void WorldJointServo::set_present(double angle_rad, double velocity_rad_s) {
  present_tick_ = present_tick_from_radians(calibration_, angle_rad);
  present_speed_ = present_speed_from_joint_velocity(calibration_, velocity_rad_s);
  moving_ = velocity_rad_s != 0.0 ? 1 : 0;
}

double WorldJointServo::goal_rad() const {
  return calibration_.radians_from_ticks(registers_.register16(addr::kGoalPosition));
}

double WorldJointServo::speed_limit_rad_s() const {
  if (!registers_.torque_enabled()) {
    return 0.0;
  }
  return joint_speed_from_moving_speed(registers_.register16(addr::kMovingSpeed),
                                       registers_.no_load_speed_rad_s());
}

bool WorldJointServo::take_command_changed() {
  const bool changed = command_changed_;
  command_changed_ = false;
  return changed;
}

}  // namespace fidseek::sim::sil
