#pragma once
// Angles: pi and the wrap into (-pi, pi]. Standard library only, so the drivers' codecs and the
// simulator's emulators share it with the algorithms.

#include <cmath>

namespace fidseek {

inline constexpr double kPi = 3.14159265358979323846;

// `a` (rad) wrapped into (-pi, pi]: a - 2 pi k for the whole k that lands it there. fmod is exact,
// and so is the one correction after it (|fmod| < 2 pi and the result lies within a factor 2 of
// it, Sterbenz), so the result is a - 2 pi k as exactly as the double nearest pi allows.
[[nodiscard]] inline double wrap_angle(double a) {
  double wrapped = std::fmod(a, 2.0 * kPi);
  if (wrapped <= -kPi) {
    wrapped += 2.0 * kPi;
  } else if (wrapped > kPi) {
    wrapped -= 2.0 * kPi;
  }
  return wrapped;
}

}  // namespace fidseek
