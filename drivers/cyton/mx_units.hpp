#pragma once
// Conversions between MX device units and SI (reference/cyton-dynamixel.md, "Units"): position
// 0..4095 over one turn, moving speed 0.114 rpm per count (0 = no limit), present speed 0.11 rpm
// per count and present load 0.1 % per count, each with bit 10 for the direction (set = CW, the
// direction of decreasing position). Joint calibration (init/min/max, reversal) is separate, in
// joint_calibration.hpp: these functions know only the servo.

#include <cstdint>

#include "algorithms/common/angle.hpp"

namespace fidseek::drivers::dynamixel::mx {

inline constexpr int kTicksPerTurn = 4096;
inline constexpr std::uint16_t kMaxPositionTick = 4095;
inline constexpr double kRadiansPerTick = 2.0 * kPi / kTicksPerTurn;
inline constexpr double kMovingSpeedRpmPerCount = 0.114;
inline constexpr double kPresentSpeedRpmPerCount = 0.11;
inline constexpr double kLoadFractionPerCount = 0.001;  // 0.1 % of maximum torque
inline constexpr std::uint16_t kMaxMovingSpeedCount = 1023;
inline constexpr std::uint16_t kDirectionBit = 1U << 10U;
inline constexpr std::uint16_t kMagnitudeMask = kDirectionBit - 1U;

[[nodiscard]] constexpr double rad_per_s_from_rpm(double rpm) { return rpm * 2.0 * kPi / 60.0; }
[[nodiscard]] constexpr double rpm_from_rad_per_s(double rad_per_s) {
  return rad_per_s * 60.0 / (2.0 * kPi);
}

struct MovingSpeed {
  std::uint16_t count = 1;
  bool clamped = false;  // the request was outside 1..1023 counts (or not a number)
};

// A speed limit in rad/s as a Moving Speed count. Never 0 (which the servo reads as "no limit"):
// anything slower than one count (including 0, negative and NaN) becomes 1 and is flagged, and
// anything faster than 1023 counts becomes 1023 and is flagged.
[[nodiscard]] MovingSpeed moving_speed_from_rad_per_s(double rad_per_s);
// Moving Speed count to rad/s; 0 ("no limit") gives 0, callers decide what no limit means.
[[nodiscard]] double rad_per_s_from_moving_speed(std::uint16_t count);

// Present Speed / Present Load registers: signed, positive in the direction of increasing ticks.
[[nodiscard]] double rad_per_s_from_present_speed(std::uint16_t raw);
[[nodiscard]] std::uint16_t present_speed_from_rad_per_s(double rad_per_s);
[[nodiscard]] double load_fraction_from_present_load(std::uint16_t raw);
[[nodiscard]] std::uint16_t present_load_from_load_fraction(double fraction);

// Little-endian 16-bit registers.
[[nodiscard]] constexpr std::uint16_t read_u16(const std::uint8_t* bytes) {
  return static_cast<std::uint16_t>(bytes[0] | (bytes[1] << 8U));
}
constexpr void write_u16(std::uint16_t value, std::uint8_t* bytes) {
  bytes[0] = static_cast<std::uint8_t>(value & 0xFFU);
  bytes[1] = static_cast<std::uint8_t>(value >> 8U);
}

}  // namespace fidseek::drivers::dynamixel::mx
