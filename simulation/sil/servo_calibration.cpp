#include "simulation/sil/servo_calibration.hpp"

#include <cmath>

#include "drivers/cyton/mx_units.hpp"

namespace fidseek::sim::sil {

namespace mx = drivers::dynamixel::mx;
using drivers::cyton::JointCalibration;

ArmCalibration cyton_default_calibration() {
  // drivers/cyton/cyton_config.hpp, CytonConfig::joints (reference/cyton-dynamixel.md, "Bus").
  return ArmCalibration{{{2037, 323, 3751},
                         {2067, 888, 3246},
                         {2050, 876, 3229},
                         {2070, 845, 3296},
                         {2037, 655, 3175},
                         {2050, 741, 3335},
                         {2040, 334, 3747}}};
}

std::uint16_t present_tick_from_radians(const JointCalibration& c, double radians) {
  if (!std::isfinite(radians)) {
    return c.init;
  }
  // tick = init + direction * q / (2 pi / 4096)
  const double tick =
      std::round(static_cast<double>(c.init) + c.direction() * radians / mx::kRadiansPerTick);
  const double bounded =
      tick < 0.0 ? 0.0 : (tick > mx::kMaxPositionTick ? mx::kMaxPositionTick : tick);
  return static_cast<std::uint16_t>(bounded);
}

std::uint16_t present_speed_from_joint_velocity(const JointCalibration& c, double radians_per_s) {
  return mx::present_speed_from_rad_per_s(c.direction() * radians_per_s);
}

double joint_speed_from_moving_speed(std::uint16_t count, double no_load_speed_rad_s) {
  const auto magnitude = static_cast<std::uint16_t>(count & mx::kMagnitudeMask);
  if (magnitude == 0) {
    return no_load_speed_rad_s;
  }
  const double speed = mx::rad_per_s_from_moving_speed(magnitude);
  return speed > no_load_speed_rad_s ? no_load_speed_rad_s : speed;
}

}  // namespace fidseek::sim::sil
