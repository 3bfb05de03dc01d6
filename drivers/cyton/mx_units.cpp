#include "drivers/cyton/mx_units.hpp"

#include <cmath>

#include "drivers/cyton/mx2_control_table.hpp"
#include "drivers/cyton/mx_control_table.hpp"

namespace fidseek::drivers::dynamixel::mx {

namespace {

// Signed magnitude with bit 10 = CW (negative), rounded to the nearest count, saturated.
std::uint16_t encode_directional(double value_in_counts) {
  const double magnitude = std::fabs(value_in_counts);
  const double rounded = std::round(magnitude);
  const std::uint16_t count = rounded >= static_cast<double>(kMagnitudeMask)
                                  ? kMagnitudeMask
                                  : static_cast<std::uint16_t>(rounded);
  return value_in_counts < 0.0 && count != 0 ? static_cast<std::uint16_t>(count | kDirectionBit)
                                             : count;
}

double decode_directional(std::uint16_t raw) {
  const double magnitude = static_cast<double>(raw & kMagnitudeMask);
  return (raw & kDirectionBit) != 0 ? -magnitude : magnitude;
}

}  // namespace

const char* model_name(std::uint16_t model_number) {
  switch (model_number) {
    case model::kAx12:
      return "AX-12";
    case model::kMx28:
      return "MX-28";
    case model::kMx64:
      return "MX-64";
    case model::kMx106:
      return "MX-106";
    case mx2::model::kMx28:
      return "MX-28(2.0)";
    case mx2::model::kMx64:
      return "MX-64(2.0)";
    case mx2::model::kMx106:
      return "MX-106(2.0)";
    default:
      return "unknown";
  }
}

MovingSpeed moving_speed_from_rad_per_s(double rad_per_s) {
  // Moving Speed: count = rpm / 0.114 (reference "Units").
  const double counts = rpm_from_rad_per_s(rad_per_s) / kMovingSpeedRpmPerCount;
  if (!(counts >= 0.5)) {  // also catches NaN
    return MovingSpeed{1, true};
  }
  if (counts > static_cast<double>(kMaxMovingSpeedCount) + 0.5) {
    return MovingSpeed{kMaxMovingSpeedCount, true};
  }
  return MovingSpeed{static_cast<std::uint16_t>(std::lround(counts)), false};
}

double rad_per_s_from_moving_speed(std::uint16_t count) {
  return rad_per_s_from_rpm(static_cast<double>(count) * kMovingSpeedRpmPerCount);
}

double rad_per_s_from_present_speed(std::uint16_t raw) {
  return rad_per_s_from_rpm(decode_directional(raw) * kPresentSpeedRpmPerCount);
}

std::uint16_t present_speed_from_rad_per_s(double rad_per_s) {
  return encode_directional(rpm_from_rad_per_s(rad_per_s) / kPresentSpeedRpmPerCount);
}

double load_fraction_from_present_load(std::uint16_t raw) {
  return decode_directional(raw) * kLoadFractionPerCount;
}

std::uint16_t present_load_from_load_fraction(double fraction) {
  return encode_directional(fraction / kLoadFractionPerCount);
}

}  // namespace fidseek::drivers::dynamixel::mx
