#include "simulation/world/base_motion.hpp"

#include <cmath>

#include "algorithms/common/angle.hpp"

namespace fidseek::sim {

BaseMotion::BaseMotion(const BaseDynamics& dynamics, const BaseErrorModel& errors,
                       const BasePose& nominal_start, std::uint64_t seed)
    : dynamics_(dynamics),
      errors_(errors),
      jitter_rng_(SplitMix64(seed).next()),
      walk_rng_(SplitMix64(SplitMix64(seed).next()).next()),
      true_pose_(nominal_start),
      odometry_(nominal_start),
      commanded_heading_(nominal_start.heading) {
  // The per-run draws have a stream of their own, so the jitter settings never change them.
  Xoshiro256StarStar run_rng(seed);
  const NormalPair start = standard_normal_pair(run_rng);
  const NormalPair heading_and_scale = standard_normal_pair(run_rng);
  run_errors_.start_position_error = errors.start_position_sigma * Vec2(start.first, start.second);
  run_errors_.heading_error = errors.heading_error_sigma * heading_and_scale.first;
  run_errors_.speed_scale_error = errors.speed_scale_sigma * heading_and_scale.second;
  true_pose_.position += run_errors_.start_position_error;
  true_pose_.heading += run_errors_.heading_error;
  // Jitter starts in its stationary distribution.
  const NormalPair jitter = standard_normal_pair(jitter_rng_);
  speed_jitter_ = errors.speed_jitter_sigma * jitter.first;
  heading_jitter_ = errors.heading_jitter_sigma * jitter.second;
  true_pose_.heading += heading_jitter_;
}

void BaseMotion::command(double speed, double heading) {
  commanded_speed_ = speed;
  commanded_heading_ = heading;
}

void BaseMotion::step(double h) {
  if (h != cached_h_) {
    cached_h_ = h;
    speed_phi_ = errors_.speed_jitter_tau > 0.0 ? std::exp(-h / errors_.speed_jitter_tau) : 0.0;
    speed_drive_ = errors_.speed_jitter_sigma * std::sqrt(1.0 - speed_phi_ * speed_phi_);
    heading_phi_ =
        errors_.heading_jitter_tau > 0.0 ? std::exp(-h / errors_.heading_jitter_tau) : 0.0;
    heading_drive_ = errors_.heading_jitter_sigma * std::sqrt(1.0 - heading_phi_ * heading_phi_);
  }

  // Controller side: encoder speed ramp and odometric heading slew. The distance over the step
  // is the exact integral of the ramp; the heading used for it is the step's mean heading (exact
  // while the heading holds, second order while it turns).
  const Ramp speed = ramp_toward(wheel_speed_, commanded_speed_, dynamics_.acceleration, h);
  const double heading_gap = wrap_angle(commanded_heading_ - odometry_.heading);
  const double heading_target = odometry_.heading + heading_gap;
  const Ramp heading = ramp_toward(odometry_.heading, heading_target, dynamics_.max_turn_rate, h);
  const double odometry_mid_heading = heading.integral / h;
  const double wheel_distance = speed.integral;
  // A base at rest stays put: the jitter is a rolling effect (tread slip, caster shimmy, the
  // floor passing under the wheels), and a stopped Pioneer holds its wheels still, so neither
  // its position nor its heading creeps, and the jitter processes wait for the wheels to turn.
  // (The heading's own test is whether it changed: a gap of an ulp that the odometry heading
  // cannot absorb, once it has wound past a turn, is no turn.)
  if (wheel_distance == 0.0 && speed.end_value == 0.0 && heading.end_value == odometry_.heading) {
    true_velocity_ = Vec2::Zero();
    return;
  }

  odometry_.position +=
      wheel_distance * Vec2(std::cos(odometry_mid_heading), std::sin(odometry_mid_heading));

  // Ground truth: the same wheel motion through the per-run errors, plus the jitter at the
  // start of the step (held over it).
  const double true_distance =
      wheel_distance * (1.0 + run_errors_.speed_scale_error) + speed_jitter_ * h;
  const double true_heading =
      odometry_mid_heading + run_errors_.heading_error + heading_jitter_ + heading_walk_;
  const Vec2 direction(std::cos(true_heading), std::sin(true_heading));
  true_pose_.position += true_distance * direction;
  true_velocity_ = (true_distance / h) * direction;

  wheel_speed_ = speed.end_value;
  odometry_.heading = heading.end_value;

  if (speed_drive_ > 0.0 || heading_drive_ > 0.0) {
    const NormalPair n = standard_normal_pair(jitter_rng_);
    speed_jitter_ = speed_phi_ * speed_jitter_ + speed_drive_ * n.first;
    heading_jitter_ = heading_phi_ * heading_jitter_ + heading_drive_ * n.second;
  }
  if (errors_.heading_walk_sigma > 0.0 && wheel_distance != 0.0) {
    heading_walk_ += errors_.heading_walk_sigma * std::sqrt(std::abs(wheel_distance)) *
                     standard_normal_pair(walk_rng_).first;
  }
  true_pose_.heading =
      odometry_.heading + run_errors_.heading_error + heading_jitter_ + heading_walk_;
}

}  // namespace fidseek::sim
