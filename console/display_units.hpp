#pragma once
// The units an operator reads on the screen, converted from SI at this one boundary: speeds in
// cm/s (the paper quotes v_b in cm/s, sec. 3), position errors in mm, loop timing in ms, angles
// in degrees.

namespace fidseek::console {

[[nodiscard]] constexpr double metres_per_second_to_cm_per_second(double v) { return v * 100.0; }
[[nodiscard]] constexpr double cm_per_second_to_metres_per_second(double v) { return v / 100.0; }
[[nodiscard]] constexpr double metres_to_millimetres(double d) { return d * 1000.0; }
[[nodiscard]] constexpr double seconds_to_milliseconds(double t) { return t * 1000.0; }
[[nodiscard]] constexpr double radians_to_degrees(double a) {
  return a * (180.0 / 3.14159265358979323846);
}

}  // namespace fidseek::console
