#include <cmath>
#include <cstdint>
#include <limits>

#include "drivers/cyton/mx2_control_table.hpp"
#include "drivers/cyton/mx_units.hpp"

namespace fidseek::drivers::dynamixel::mx2 {

double rad_per_s_from_velocity(std::int32_t units) {
  // e-manual MX(2.0) Present Velocity / Profile Velocity: 0.229 rpm per unit.
  return mx::rad_per_s_from_rpm(static_cast<double>(units) * kVelocityRpmPerUnit);
}

std::int32_t velocity_from_rad_per_s(double rad_per_s) {
  const double units = mx::rpm_from_rad_per_s(rad_per_s) / kVelocityRpmPerUnit;
  if (!std::isfinite(units)) {
    return 0;
  }
  constexpr double kMax = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  const double bounded = units > kMax ? kMax : (units < -kMax ? -kMax : units);
  return static_cast<std::int32_t>(std::lround(bounded));
}

}  // namespace fidseek::drivers::dynamixel::mx2
