#pragma once
// The one scenario every benchmark and its naive twin run: the paper's first fiducial, a base at
// 2 cm/s predicted 10 s ahead from a 3.3 mm start-pose error, a 0.4 m/s tool.

#include "algorithms/common/geometry.hpp"
#include "algorithms/estimation/constant_velocity_filter.hpp"
#include "algorithms/search/belief_grid.hpp"
#include "algorithms/search/constant_speed_motion.hpp"

namespace fidseek::bench {

struct Scenario {
  Vec2 base_mean;
  Mat2 base_covariance;
  Vec2 fiducial = Vec2(0.94, 0.34);
  Vec2 base_velocity = Vec2(0.02, 0.0);
  Vec2 spiral_centre = Vec2(0.30, 0.20);
};

inline Scenario make_scenario() {
  const double var = 3.3e-3 * 3.3e-3;
  estimation::ConstantVelocityFilter f(
      estimation::Vec4(0.44, 0.02, 0.14, 0.0),
      estimation::Vec4(var, 1e-6, var, 1e-6).asDiagonal().toDenseMatrix());
  // Expected at (0.64, 0.14) after 10 s, so the fiducial is 0.30 m ahead and 0.20 m to the left,
  // inside the 0.45 m reach like the spiral centre. One 10 s step (fiducial to fiducial at 2 cm/s)
  // with the paper's per-step noise: variance 1.1e-5 + 1e-6 * 100 + 3e-4 = 4.1e-4 m^2, sigma ~ 20
  // mm: some 60 cells of 14 mm.
  (void)f.predict(10.0);
  Scenario s;
  s.base_mean = f.position_marginal().mean;
  s.base_covariance = f.position_marginal().covariance;
  return s;
}

// The bayesian benchmarks' prior, like the hard world's first fiducial: sigma 20 mm along the
// track, 9 mm across.
inline Mat2 bayesian_prior() {
  return Vec2(0.020 * 0.020, 0.009 * 0.009).asDiagonal().toDenseMatrix();
}
// How that error grows while the plan runs (belief_grid.hpp ErrorGrowth): the prior's position
// part, 0.76 mm/s along and 0.34 mm/s across, the belief started 10 s after the filter's last
// update. G then grows 1.3 % per second per axis (1.8 % in Frobenius norm): the median over the
// plans of a hard.toml sweep (bayesian, 3 repetitions x 9 speeds, 314 plans; 10th-90th
// percentile 0.8-4.2 %), so the plan's masses are refreshed through a moving G as they are in a
// mission.
inline search::ErrorGrowth bayesian_growth() {
  search::ErrorGrowth growth;
  growth.pp = bayesian_prior();
  growth.vv = Vec2(0.00076 * 0.00076, 0.00034 * 0.00034).asDiagonal().toDenseMatrix();
  growth.belief_tau = 10.0;
  return growth;
}

inline search::ConstantSpeedParams tool_model() {
  search::ConstantSpeedParams p;
  p.start = Vec2(0.3, 0.0);
  p.speed = 0.4;
  p.settle_time = 0.2;
  p.reach_centre = Vec2::Zero();
  p.reach_radius = 0.45;
  return p;
}

}  // namespace fidseek::bench
