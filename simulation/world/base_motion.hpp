#pragma once
// The Pioneer base in the simulated world: its true pose, integrated at the physics step from
// the commanded speed and heading through the error model below, and what the robot believes,
// its dead-reckoned wheel odometry.
//
// Model (W frame, metres, seconds, radians):
//
//   wheel speed    v_w(t):  ramps toward the commanded speed at `acceleration` (the ARCOS speed
//                           loop tracks its encoders, so this is also what odometry measures)
//   odometry head. th_o(t): slews toward the commanded heading at `max_turn_rate` (the ARCOS
//                           heading loop holds its own odometric heading)
//   true speed     v(t)   = v_w(t) (1 + s) + j_v(t)
//   true heading   th(t)  = th_o(t) + e_th + j_th(t) + w_th(d)
//   true position  p(0)   = p_nominal + e_p,  dp/dt = v(t) [cos th(t), sin th(t)]
//   odometry       o(0)   = p_nominal,        do/dt = v_w(t) [cos th_o(t), sin th_o(t)]
//
// Per run: start-position error e_p ~ N(0, sigma_p^2 I), heading error e_th ~ N(0, sigma_th^2),
// speed-scale error s ~ N(0, sigma_s^2). Jitter j_v, j_th: first-order Gauss-Markov processes
// (stationary sigma, time constant tau), started from their stationary distribution and advanced
// exactly for any step h: j <- phi j + sigma sqrt(1 - phi^2) n, phi = exp(-h / tau), n ~ N(0,1).
// Jitter is a rolling effect: over a step with the wheels at rest and not turning, neither pose
// moves and the jitter processes do not advance (a stopped base does not creep).
// Heading drift w_th: a random walk in the distance driven d, w_th(0) = 0,
// w_th <- w_th + sigma_w sqrt(|dd|) n: the left/right rolling radii change along the floor
// (tile joints, dust, tyre temperature), so the heading the wheels hold wanders and an error
// learnt at one fiducial is stale at the next. Its own random stream: sigma_w = 0 leaves every
// other draw as it was.
// The scale, heading and jitter errors are ground-contact effects (tyre radius, slip, floor,
// initial alignment) that the encoders do not see, which is why odometry drifts from the truth.
// Every number and its rationale is in simulation/scenarios/paper.toml.

#include "algorithms/common/geometry.hpp"
#include "algorithms/common/random.hpp"
#include "simulation/world/ramp.hpp"

#include <cstdint>

namespace fidseek::sim {

struct BasePose {
  Vec2 position = Vec2::Zero();
  double heading = 0.0;
};

struct BaseDynamics {
  double acceleration = 0.3;    // m/s^2, speed ramp (ARCOS TransAccel/TransDecel 300 mm/s^2)
  double max_turn_rate = 1.74;  // rad/s, heading slew limit (reference/pioneer-arcos.md)
};

struct BaseErrorModel {
  double start_position_sigma = 0.0033;   // m per axis: 99 % of draws inside 1 cm (paper 3.2)
  double heading_error_sigma = 0.0026;    // rad (0.15 deg), per run
  double speed_scale_sigma = 0.005;       // relative, per run
  double speed_jitter_sigma = 0.0003;     // m/s, stationary sigma of j_v
  double speed_jitter_tau = 0.5;          // s
  double heading_jitter_sigma = 0.00035;  // rad (0.02 deg), stationary sigma of j_th
  double heading_jitter_tau = 2.0;        // s
  double heading_walk_sigma = 0.0;        // rad per sqrt(m) driven, sigma_w of w_th
};

// The per-run draws, kept so a run's ground truth can be reported and tested.
struct BaseRunErrors {
  Vec2 start_position_error = Vec2::Zero();
  double heading_error = 0.0;
  double speed_scale_error = 0.0;
};

class BaseMotion {
 public:
  // Draws the per-run errors and the initial jitter from `seed`; both poses start at rest.
  BaseMotion(const BaseDynamics& dynamics, const BaseErrorModel& errors,
             const BasePose& nominal_start, std::uint64_t seed);

  // Commanded translational speed (m/s, forward positive) and absolute heading (rad, W).
  void command(double speed, double heading);
  // Advances both poses by h > 0 seconds.
  void step(double h);

  [[nodiscard]] const BasePose& true_pose() const { return true_pose_; }
  [[nodiscard]] const BasePose& odometry() const { return odometry_; }
  // True ground velocity in W (m/s) over the last step.
  [[nodiscard]] const Vec2& true_velocity() const { return true_velocity_; }
  // Encoder speed v_w (m/s): what the controller reports.
  [[nodiscard]] double wheel_speed() const { return wheel_speed_; }
  [[nodiscard]] const BaseRunErrors& run_errors() const { return run_errors_; }
  [[nodiscard]] double speed_jitter() const { return speed_jitter_; }
  [[nodiscard]] double heading_jitter() const { return heading_jitter_; }
  [[nodiscard]] double heading_walk() const { return heading_walk_; }

 private:
  BaseDynamics dynamics_;
  BaseErrorModel errors_;
  Xoshiro256StarStar jitter_rng_;
  Xoshiro256StarStar walk_rng_;
  BaseRunErrors run_errors_;
  BasePose true_pose_;
  BasePose odometry_;
  Vec2 true_velocity_ = Vec2::Zero();
  double commanded_speed_ = 0.0;
  double commanded_heading_ = 0.0;
  double wheel_speed_ = 0.0;
  double speed_jitter_ = 0.0;
  double heading_jitter_ = 0.0;
  double heading_walk_ = 0.0;
  // Gauss-Markov factors for the last step length (exp is only recomputed when h changes).
  double cached_h_ = -1.0;
  double speed_phi_ = 0.0;
  double speed_drive_ = 0.0;
  double heading_phi_ = 0.0;
  double heading_drive_ = 0.0;
};

}  // namespace fidseek::sim
