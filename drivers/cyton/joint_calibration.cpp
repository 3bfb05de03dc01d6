#include "drivers/cyton/joint_calibration.hpp"

#include <cmath>

#include "drivers/cyton/mx_units.hpp"

namespace fidseek::drivers::cyton {

namespace mx = dynamixel::mx;

bool JointCalibration::valid() const {
  return min <= mx::kMaxPositionTick && max <= mx::kMaxPositionTick && min != max &&
         init >= lowest_tick() && init <= highest_tick();
}

double JointCalibration::radians_from_ticks(std::uint16_t tick) const {
  // angle = (tick - init) * 2 pi / 4096, sign flipped for a reversed joint.
  const double offset = static_cast<double>(tick) - static_cast<double>(init);
  return direction() * offset * mx::kRadiansPerTick;
}

double JointCalibration::min_angle() const {
  const double a = radians_from_ticks(min);
  const double b = radians_from_ticks(max);
  return a < b ? a : b;
}

double JointCalibration::max_angle() const {
  const double a = radians_from_ticks(min);
  const double b = radians_from_ticks(max);
  return a > b ? a : b;
}

GoalTick ticks_from_radians(const JointCalibration& calibration, double radians) {
  if (!std::isfinite(radians)) {
    return GoalTick{calibration.init, true, false};
  }
  // tick = init + direction * angle * 4096 / (2 pi), inverse of radians_from_ticks.
  const double tick = static_cast<double>(calibration.init) +
                      calibration.direction() * radians / mx::kRadiansPerTick;
  const double low = calibration.lowest_tick();
  const double high = calibration.highest_tick();
  // Half a tick of slack so that an angle read back from a limit tick is not called a clamp.
  if (tick < low - 0.5) {
    return GoalTick{calibration.lowest_tick(), true, true};
  }
  if (tick > high + 0.5) {
    return GoalTick{calibration.highest_tick(), true, true};
  }
  const double rounded = std::round(tick);
  const double bounded = rounded < low ? low : (rounded > high ? high : rounded);
  return GoalTick{static_cast<std::uint16_t>(bounded), false, true};
}

}  // namespace fidseek::drivers::cyton
