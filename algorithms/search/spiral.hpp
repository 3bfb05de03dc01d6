#pragma once
// Deterministic search points: the Archimedean spiral of paper eq. 1, made precise in DESIGN.md.
//
// Eq. 1 writes x_k = R phi_k cos(phi_k), y_k = R phi_k sin(phi_k). Read as an Archimedean
// spiral r = a phi with turn pitch 2 pi a (the radial gap between consecutive turns), sampled
// every dphi from phi = 0 (the centre itself is the first point) while r <= R:
//
//   s_k = centre + a phi_k [cos phi_k, sin phi_k],  phi_k = k dphi,  k = 0, 1, ...,  a phi_k <= R
//
// With the defaults (pitch 12 mm, dphi = pi/5, R = 40 mm) that is k = 0..33, 34 points.

#include "algorithms/common/angle.hpp"
#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/search/search_status.hpp"

#include <cmath>
#include <cstddef>

namespace fidseek::search {

struct SpiralParams {
  double pitch = 0.012;           // m between turns (inside the 12.7 mm collimator aperture)
  double angle_step = kPi / 5.0;  // dphi, rad (paper sec. 3)
  double outer_radius = 0.04;     // R, m (paper sec. 3)
};

// a = pitch / (2 pi), m/rad.
[[nodiscard]] double spiral_coefficient(const SpiralParams& params);
// Number of points the spiral has (k = 0 .. floor(R / (a dphi))); 0 if the parameters are not
// positive and finite.
[[nodiscard]] std::size_t spiral_point_count(const SpiralParams& params);
// The k-th point about the origin (eq. 1).
[[nodiscard]] Vec2 spiral_point(const SpiralParams& params, std::size_t k);

// Writes the spiral about `centre` into `out` (cleared first). If the spiral has more points
// than Capacity, `out` holds the first Capacity points and kCapacityExceeded is returned.
template <std::size_t Capacity>
[[nodiscard]] SearchStatus spiral_points(const Vec2& centre, const SpiralParams& params,
                                         FixedVector<Vec2, Capacity>& out) {
  out.clear();
  if (!centre.allFinite()) {
    return SearchStatus::kNotFinite;
  }
  const std::size_t count = spiral_point_count(params);
  if (count == 0) {
    return SearchStatus::kInvalidParameters;
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (!out.push_back(centre + spiral_point(params, k))) {
      return SearchStatus::kCapacityExceeded;
    }
  }
  return SearchStatus::kOk;
}

}  // namespace fidseek::search
