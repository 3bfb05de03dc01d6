#pragma once
// Configuration of one run of algorithm 1: the artifact, the base motion, the search method and
// its parameters (DESIGN.md "The paper, made precise"; every default is the paper's).

#include <cstddef>
#include <cstdint>

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/estimation/constant_velocity_filter.hpp"
#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/kinematic_motion_planner.hpp"
#include "algorithms/kinematics/reach.hpp"
#include "algorithms/search/iterative_retiming.hpp"
#include "algorithms/search/spiral.hpp"

namespace fidseek::mission {

inline constexpr std::size_t kMaxFiducials = 16;

// Which covariance the stochastic search samples (eq. 6). The mean is always the filter's
// prediction to the search start.
enum class SamplingCovariance : std::uint8_t {
  // Eq. 6 as written, s_k ~ N(x(t|t), Sigma(t|t)): the position covariance of the last update.
  kPosterior,
  // The full prediction A Sigma A^T + Sigma_ww to the search start. With the paper's per-step
  // Sigma_ww (velocity variance 2e-4 (m/s)^2) and ~10 s between fiducials this gives a
  // position sigma of ~0.15 m, far wider than the arm's 4 cm search: kept to measure it.
  kPredicted,
};

enum class SearchMethod : std::uint8_t {
  kStochastic,  // Kalman-predicted, sampled, discretised, ordered, compensated, retimed
  kSpiral,      // spiral about the dead-reckoned expected position, compensated, retimed
};

const char* to_string(SearchMethod method);

struct MissionConfig {
  SearchMethod method = SearchMethod::kStochastic;
  // p_i in W, in the order they are searched (paper table 1).
  FixedVector<Vec2, kMaxFiducials> fiducials;

  // Base motion (alg. 1 line 1): constant speed along a constant heading.
  double base_speed = 0.02;   // v_b, m/s
  double base_heading = 0.0;  // theta_b, rad

  // Filter initialisation (stochastic): the start pose is known to sigma_position per axis
  // (DESIGN.md: 99 % of draws inside 1 cm -> 3.3 mm), the velocity to sigma_velocity per axis.
  Vec2 start_position = Vec2::Zero();
  double start_position_sigma = 3.3e-3;  // m
  double start_velocity_sigma = 1.0e-3;  // m/s
  estimation::FilterParams filter;

  // Stochastic search (sec. 2.1.2-2.1.3).
  SamplingCovariance sampling = SamplingCovariance::kPosterior;
  std::size_t sample_count = 256;  // n_s
  double grid_pitch = 0.014;       // gamma, m
  // Spiral search (sec. 2.1.1, eq. 1).
  search::SpiralParams spiral;
  // Retiming (alg. 2): n_i.
  search::RetimingParams retiming;
  // Base-velocity compensation (eq. 7). Off only to measure what it buys: the points are then
  // commanded where they were planned relative to the base at the plan's start.
  bool compensate_base_motion = true;

  // Arm.
  kinematics::ArmConfig arm;
  kinematics::PlannerConfig planner;
  kinematics::ReachOptions reach;

  // The filter's observation of an interception (stochastic): the tool's ground point halfway
  // (in time) between the rising and the falling edge, the chord's midpoint, rather than at
  // the rising edge, which is biased by up to the aperture radius along the motion. Falls back
  // to the rising edge when no falling edge comes within observation_timeout.
  bool observe_at_chord_midpoint = true;
  double observation_timeout = 2.0;  // s

  // A rising edge counts as fiducial i only if the tool's believed ground point is within this
  // distance of p_i; farther, the beam has crossed another fiducial's tube (they stand 0.18 to
  // 0.25 m apart) and the edge is reported as kForeignReflector, not as a hit.
  double interception_gate = 0.08;  // m

  // A sensor that stays on for longer than this is stuck (a real crossing of a 12.7 mm aperture
  // at search speeds lasts well under a second): the run stops.
  double sensor_stuck_after = 5.0;  // s

  std::uint64_t seed = 1;  // the stochastic sampler's generator
};

}  // namespace fidseek::mission
