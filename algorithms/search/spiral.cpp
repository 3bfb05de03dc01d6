#include "algorithms/search/spiral.hpp"

#include <cmath>

namespace fidseek::search {

namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

double spiral_coefficient(const SpiralParams& params) { return params.pitch / (2.0 * kPi); }

std::size_t spiral_point_count(const SpiralParams& params) {
  if (!positive_finite(params.pitch) || !positive_finite(params.angle_step) ||
      !positive_finite(params.outer_radius)) {
    return 0;
  }
  // Largest k with a k dphi <= R. The relative slack keeps a last point that lands on R up to
  // rounding (e.g. R = 2 turns exactly).
  const double steps = params.outer_radius / (spiral_coefficient(params) * params.angle_step);
  constexpr double kMaxSteps = 1e9;
  if (!(steps < kMaxSteps)) {
    return 0;
  }
  return static_cast<std::size_t>(std::floor(steps * (1.0 + 1e-12))) + 1;
}

Vec2 spiral_point(const SpiralParams& params, std::size_t k) {
  // eq. 1 with r = a phi: s_k = a phi_k [cos phi_k, sin phi_k], phi_k = k dphi
  const double phi = static_cast<double>(k) * params.angle_step;
  const double r = spiral_coefficient(params) * phi;
  return Vec2(r * std::cos(phi), r * std::sin(phi));
}

}  // namespace fidseek::search
