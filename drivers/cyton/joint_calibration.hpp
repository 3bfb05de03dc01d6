#pragma once
// Per-joint tick <-> radian calibration of the Cyton (reference/cyton-dynamixel.md, "Bus"):
//
//   angle = (tick - init) * 2 pi / 4096, negated where the joint is reversed (min > max)
//
// min/max are the joint's tick limits in either order; goals outside them are clamped and the
// clamp is reported. Pure arithmetic, no heap.

#include <cstdint>

namespace fidseek::drivers::cyton {

struct JointCalibration {
  std::uint16_t init = 2048;  // tick at angle 0
  std::uint16_t min = 0;      // tick limit on the side of negative angles
  std::uint16_t max = 4095;   // tick limit on the side of positive angles (min > max: reversed)

  [[nodiscard]] bool reversed() const { return min > max; }
  [[nodiscard]] std::uint16_t lowest_tick() const { return reversed() ? max : min; }
  [[nodiscard]] std::uint16_t highest_tick() const { return reversed() ? min : max; }
  // +1 or -1: joint angle direction per servo tick direction.
  [[nodiscard]] double direction() const { return reversed() ? -1.0 : 1.0; }
  // init inside the limits, limits inside 0..4095.
  [[nodiscard]] bool valid() const;

  [[nodiscard]] double radians_from_ticks(std::uint16_t tick) const;
  // Angle limits in radians (min_angle <= max_angle even for a reversed joint).
  [[nodiscard]] double min_angle() const;
  [[nodiscard]] double max_angle() const;
};

struct GoalTick {
  std::uint16_t tick = 0;
  bool clamped = false;  // the angle was outside the joint limits (or NaN: tick = init)
  bool valid = true;     // false for NaN or infinite input
};

[[nodiscard]] GoalTick ticks_from_radians(const JointCalibration& calibration, double radians);

}  // namespace fidseek::drivers::cyton
