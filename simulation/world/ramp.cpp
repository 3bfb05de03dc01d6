#include "simulation/world/ramp.hpp"

#include <cmath>

namespace fidseek::sim {

Ramp ramp_toward(double value, double target, double rate, double h) {
  const double gap = target - value;
  const double reach_time = std::abs(gap) / rate;
  if (reach_time >= h) {
    const double end = value + std::copysign(rate * h, gap);
    return Ramp{end, 0.5 * (value + end) * h};
  }
  return Ramp{target, 0.5 * (value + target) * reach_time + target * (h - reach_time)};
}

}  // namespace fidseek::sim
