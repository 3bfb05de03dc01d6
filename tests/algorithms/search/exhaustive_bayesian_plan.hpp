#pragma once
// The `bayesian` plan's greedy choice computed the exhaustive way, for tests only: every
// candidate's disc mass recomputed at each refresh of G and after each overlapping miss, every
// candidate scored at every step. The
// plan in algorithms/search/bayesian_search.hpp keeps bounds instead and scores only what could
// win; it must choose the same points. A swept mass is summed in the order the sweep passes the
// discs, outward from the previous point. Allocates (std::vector): not for the robot.

#include "algorithms/common/geometry.hpp"
#include "algorithms/search/bayesian_search.hpp"
#include "algorithms/search/belief_grid.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace fidseek::search::testing {

// The hypotheses e_k of the points chosen, in order (the plan's point_errors).
template <std::size_t GridSide>
std::vector<Vec2> exhaustive_bayesian_points(const BayesianSearchRequest& request,
                                             const BayesianSearchParams& params,
                                             const BeliefGrid<GridSide>& belief) {
  const double c = params.detection_radius;
  const double pd = params.detection_probability;
  const double pitch = params.point_pitch > 0.0 ? params.point_pitch : std::sqrt(3.0) * c;
  auto scratch = std::make_unique<BeliefGrid<GridSide>>(belief);
  const Mat2 g_start = request.growth.map(request.tau);
  auto candidates = std::make_unique<FixedVector<Vec2, kBayesianCandidateCapacity>>();
  auto rows = std::make_unique<FixedVector<int, kBayesianCandidateCapacity>>();
  auto columns = std::make_unique<FixedVector<int, kBayesianCandidateCapacity>>();
  detail::lay_candidates(belief, pitch, g_start, *candidates, {rows.get(), columns.get()});
  const std::size_t n = candidates->size();
  std::vector<double> mass(n, 0.0);
  const auto swept = [&](std::size_t from, std::size_t to) {
    if (!params.row_sweeps || from >= n || from == to || (*rows)[from] != (*rows)[to]) {
      return std::pair<std::size_t, std::size_t>{to, to};
    }
    return to > from ? std::pair<std::size_t, std::size_t>{from + 1, to}
                     : std::pair<std::size_t, std::size_t>{to, from - 1};
  };
  double elapsed = 0.0;
  double refreshed_at = -1.0;
  Mat2 g = Mat2::Identity();
  typename BeliefGrid<GridSide>::DiscMap through_g;
  const Vec2 aim_error =
      request.fiducial - request.base_mean - rotate(request.base_heading, request.tool_ground);
  Vec2 previous = g_start.inverse() * aim_error;
  // The first sweep starts along the row of the lattice place nearest the aim.
  std::size_t previous_index = n;
  int seed_a = 0;
  int seed_b = 0;
  if (detail::nearest_lattice_place(rotate(-belief.heading(), aim_error), pitch,
                                    0.5 * std::sqrt(3.0) * pitch, seed_a, seed_b)) {
    for (std::size_t i = 0; i < n; ++i) {
      if ((*rows)[i] == seed_b && (*columns)[i] == seed_a) {
        previous_index = i;
      }
    }
  }
  double remaining = scratch->total();
  const double overlap2 = (2.0 * c + 1e-9) * (2.0 * c + 1e-9);
  std::vector<Vec2> points;
  for (std::size_t k = 0; k < params.max_points && remaining > 0.0; ++k) {
    if (refreshed_at < 0.0 || elapsed - refreshed_at >= params.growth_refresh) {
      g = request.growth.map(request.tau + elapsed);
      through_g = scratch->disc_map(g);
      for (std::size_t i = 0; i < n; ++i) {
        mass[i] = scratch->disc_mass(through_g, g * (*candidates)[i], c);
      }
      refreshed_at = elapsed;
    }
    std::size_t best = n;
    double best_score = 0.0;
    double best_time = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (mass[i] <= 0.0) {
        continue;
      }
      const auto [first, last] = swept(previous_index, i);
      double m = 0.0;
      if (first == i) {  // leftward (or a single disc): from last down to i
        for (std::size_t j = last + 1; j-- > first;) {
          m += mass[j];
        }
      } else {
        for (std::size_t j = first; j <= last; ++j) {
          m += mass[j];
        }
      }
      const double time = estimated_move_time((g * ((*candidates)[i] - previous)).norm(), params);
      if (m / time > best_score) {
        best_score = m / time;
        best = i;
        best_time = time;
      }
    }
    if (best == n || pd * mass[best] / remaining < params.min_detection_probability) {
      break;
    }
    points.push_back((*candidates)[best]);
    const auto [first, last] = swept(previous_index, best);
    for (std::size_t j = first; j <= last; ++j) {
      const Vec2 passed = g * (*candidates)[j];
      remaining -= pd * scratch->observe_miss_unnormalised(through_g, passed, c, pd);
      for (std::size_t i = 0; i < n; ++i) {
        if ((g * (*candidates)[i] - passed).squaredNorm() <= overlap2) {
          mass[i] = scratch->disc_mass(through_g, g * (*candidates)[i], c);
        }
      }
    }
    previous_index = best;
    previous = (*candidates)[best];
    elapsed += best_time;
  }
  return points;
}

}  // namespace fidseek::search::testing
