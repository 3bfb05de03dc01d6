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
#include "algorithms/search/bayesian_search.hpp"
#include "algorithms/search/bayesian_tilt_search.hpp"
#include "algorithms/search/belief_grid.hpp"
#include "algorithms/search/iterative_retiming.hpp"
#include "algorithms/search/spiral.hpp"

namespace fidseek::mission {

inline constexpr std::size_t kMaxFiducials = 16;
// A surveyed tube lean past 0.5 rad (29 deg) per axis is a typing error, not a tube: its
// reflector would be out of sight of any tool the Cyton can hold over it (TiltConfig).
inline constexpr double kMaxSurveyedLeanRad = 0.5;

// Which covariance the stochastic search samples (eq. 6). The mean is always the filter's
// prediction to the search start.
enum class SamplingCovariance : std::uint8_t {
  // Eq. 6 as the paper means it (sec. 2.1.2: "the predicted distribution"): the full
  // prediction A Sigma A^T + Sigma_ww to the search start. The default.
  kPredicted,
  // An ablation: the position covariance of the last update, Sigma(t|t), with the mean
  // predicted. Before the first hit that is P0 however far the base has driven, so every
  // re-plan searches the same few cells (measured in the paper report).
  kPosterior,
};

enum class SearchMethod : std::uint8_t {
  kStochastic,    // Kalman-predicted, sampled, discretised, ordered, compensated, retimed
  kSpiral,        // spiral about the dead-reckoned expected position, compensated, retimed
  kBayesian,      // belief with negative information, points by detection per move time
  kSpiralFilter,  // the spiral about the bayesian filter's prediction: a control
  // The 6DOF search (issue 12): the bayesian search over position and the tube's lean, each
  // point a ground crossing and a tool lean (bayesian_tilt_search.hpp).
  kBayesian6dof,
  // Its deterministic peer: the spiral about the bayesian filter's prediction, repeated at a
  // few tool leans (TiltConfig::spiral_lean).
  kSpiral6dof,
};

inline constexpr SearchMethod kAllSearchMethods[] = {
    SearchMethod::kStochastic,   SearchMethod::kSpiral,       SearchMethod::kBayesian,
    SearchMethod::kSpiralFilter, SearchMethod::kBayesian6dof, SearchMethod::kSpiral6dof};
// The tool-down methods: the paper's two, ours and its control.
inline constexpr SearchMethod kToolDownSearchMethods[] = {
    SearchMethod::kStochastic, SearchMethod::kSpiral, SearchMethod::kBayesian,
    SearchMethod::kSpiralFilter};

// "stochastic", "spiral", "bayesian", "spiral-filter", "bayesian-6dof", "spiral-6dof": the one
// spelling of each method in the CLI, CSV, firmware configuration and console.
const char* to_string(SearchMethod method);
// The method of that name; false when there is none.
[[nodiscard]] bool parse_search_method(const char* name, SearchMethod& method);
// Whether the method believes the Kalman filter (all but the spiral) rather than odometry.
[[nodiscard]] constexpr bool uses_filter(SearchMethod method) {
  return method != SearchMethod::kSpiral;
}
// Whether the method plans from a belief grid (bayesian, bayesian-6dof) over the filter's.
[[nodiscard]] constexpr bool uses_belief(SearchMethod method) {
  return method == SearchMethod::kBayesian || method == SearchMethod::kBayesian6dof;
}

// What the `bayesian` method (and the spiral-filter control) knows of the base, from the
// robot's configuration: spec-sheet and calibration figures, never a world's hidden errors.
struct BayesianConfig {
  // The filter: process noise per metre driven, wider along the track (DESIGN.md).
  estimation::FilterParams filter = distance_driven_filter();
  // The velocity prior along and across the track, as fractions of the commanded speed: the
  // distance scale of an uncalibrated Pioneer (the tyres' rolling radius is known to ~2 %) and
  // a heading aligned by eye (0.5 deg).
  double speed_scale_sigma = 0.02;
  double heading_sigma = 0.0087;  // rad
  // The tool's aim error per axis (m): joint zeros set by hand to ~0.5 deg on a ~0.3 m lever.
  // Added to the belief's prior; the filter's observations carry it too.
  double aim_sigma = 0.004;
  search::BeliefGridParams grid;
  search::BayesianSearchParams search;
  // A fiducial missed keeps its belief over position and lean (bayesian-6dof) for the next
  // one: the same base error, carried forward by the error's growth (belief_grid.hpp
  // ErrorGrowth), with every miss's negative information, so the next search starts where the
  // last one had not looked; the next tube's lean is its own (TiltBelief::respread_lean).
  // A tool-down belief (bayesian) is not carried: its misses say where the base is not only
  // if the tube stood upright, and a tube leaning past the 9.1 deg a tool-down beam can see
  // hides from it wherever the base is, so carried on, those misses push the next tube's
  // search off the base's true error (README, Decisions: +0.54 +- 0.18 fiducials in
  // tilted.toml without the carry, no change in hard.toml).
  bool carry_belief_past_miss = true;
  // Re-plan when the next point's detection probability under the belief has fallen below
  // this share of what the plan expected (the arm did not go where it was sent, or a point
  // covered what the next one was meant to).
  double replan_ratio = 0.5;
  // Negative information along the path the tool really took (the sensor sees a crossing while
  // the tool moves; bayesian_search.hpp "Row sweeps"): a miss is observed at the measured aim
  // (and lean, for the 6DOF methods) each time it has moved this many detection radii since the
  // last one; the settled points are not observed again, except with a lean belief (the wrist
  // may turn there). 0.7 c apart, consecutive discs leave no gap in a band 2 x 0.94 c
  // wide. Consecutive discs overlap, and the overlap is taken as missed twice, as two settled
  // points would be. 0: the settled points only.
  double path_observation_spacing = 0.7;

  // Where a hit puts the beam, per axis (m): the observation is the midpoint of the chord the
  // beam crossed the opening along (fiducial_search_mission.cpp settle_observation), on the
  // tube's axis along the beam's path and anywhere within c = R - r_b across it; with no
  // falling edge it is the rising edge, on the rim. sigma = c / sqrt(2), the rim's (the wider of
  // the two; the chord's across-path offset, uniform on +-c, is c / sqrt(3)): 3.8 mm for the
  // 12.7 mm tube and a 1 mm beam. The paper's Sigma_vv (13.4 mm) is 3.5 times wider than the
  // optics allow, and a filter told so learns the run's error from a hit only slowly: measured
  // in hard.toml (bayesian, 30 repetitions x 9 speeds), t_i per run falls from 2.71 s to 1.90 s.
  static constexpr double kHitSigma = 0.00535 / 1.4142135623730951;
  static Mat2 hit_noise(double sigma) { return sigma * sigma * Mat2::Identity(); }

  static estimation::FilterParams distance_driven_filter() {
    estimation::FilterParams f;
    f.noise_model = estimation::ProcessNoiseModel::kDistanceDriven;
    // Per metre: (1 mm)^2 along and across (slip the encoders do not see); the velocity's
    // relative variance along (0.1 % per sqrt(m): tyre warm-up, floor) and across (a heading
    // random walk of 0.25 deg per sqrt(m), a 0.2 % left/right rolling-radius wander).
    f.per_metre.position = Vec2(1.0e-6, 1.0e-6);
    f.per_metre.velocity = Vec2(1.0e-6, 1.9e-5);
    f.measurement_noise = hit_noise(kHitSigma);
    return f;
  }
};

// What the 6DOF methods know of the tubes' lean, and how they search it.
struct TiltConfig {
  // The lean prior (tilt_belief.hpp): per axis sigma from the robot's configuration, H from the
  // collimator's drawing.
  search::LeanPrior lean;
  // Each tube's own lean (W, tan of the lean per axis, in the fiducials' order), when the
  // artifact has been surveyed (an angle gauge on each tube, or the leans a previous run found):
  // tube i's prior is then N(tube_leans[i], lean.sigma^2 I), lean.sigma the survey's accuracy.
  // Empty: every tube's prior is about lean.mean. spiral-6dof centres its leans there too.
  FixedVector<Vec2, kMaxFiducials> tube_leans;
  // bayesian-6dof candidate leans: lean_step (a, b), |a|, |b| <= lean_rings.
  double lean_step = 0.086;
  std::size_t lean_rings = 2;
  // The plan's clock may run this far before the lattice's masses are recomputed through the
  // error's growth (s; the bayesian plan's 1 s would cost the 25-lean lattice six passes per
  // plan, while the base's error grows by ~1 mm/s at most: a 3 % scale at 3 cm/s).
  double growth_refresh = 1.0;
  // spiral-6dof: the spiral at lean 0, then at +-spiral_lean along the track and across it,
  // in that order, one plan each, over again while the fiducial is in reach. 0.1 (5.7 deg)
  // puts a tube leaning 4 deg within 1.7 deg of one of them.
  double spiral_lean = 0.1;
};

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

  // Bayesian search and the spiral-filter control.
  BayesianConfig bayesian;
  // The 6DOF methods (with the bayesian configuration above for everything but the lean).
  TiltConfig tilt;

  // Stochastic search (sec. 2.1.2-2.1.3).
  SamplingCovariance sampling = SamplingCovariance::kPredicted;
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
