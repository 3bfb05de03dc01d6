#pragma once
// What a search plan was drawn from, for `fidseek-sim samples` (the paper's figure 2): the
// filter's prediction at the plan's start (eq. 3: the distribution eq. 6 samples), and the
// moments of the bayesian method's belief grid.

#include <cstddef>

#include "algorithms/mission/fiducial_search_mission.hpp"

namespace fidseek::sim {

struct PredictedBelief {
  bool valid = false;        // false: the method uses no filter (spiral), or it cannot predict
  double filter_age = 0.0;   // s from the filter's last update to t0
  Vec2 mean = Vec2::Zero();  // b_hat(t0|t_u), W (m)
  Mat2 covariance = Mat2::Zero();  // Sigma_pp(t0|t_u), W (m^2)
};

// The filter predicted from its last update to t0, as the mission predicts it for a plan
// (one predict(t0 - t_u) on a copy). t_u is not exposed by the mission; it follows from the
// mission's believed position, b_hat(t0) = x + v (t0 - t_u), as ((b_hat(t0) - x) . v) / |v|^2.
[[nodiscard]] PredictedBelief predicted_belief(const mission::FiducialSearchMission& mission,
                                               double t0);

// Mean and covariance of a belief grid's weights at the cells' centres (belief_grid.hpp).
using GridMoments = search::BeliefMoments;
template <std::size_t N>
[[nodiscard]] GridMoments grid_moments(const search::BeliefGrid<N>& grid) {
  return grid.moments();
}

}  // namespace fidseek::sim
