#include "simulation/world/scenario_ladder.hpp"

#include <cmath>
#include <string>

namespace fidseek::sim {

namespace {

double lerp(double a, double b, double lambda) { return a + lambda * (b - a); }

// The servo's velocity limit is often infinite (no limit): interpolate its inverse, the time
// per radian, so that "no limit" at one end is a limit growing from nothing.
double lerp_limit(double a, double b, double lambda) {
  const double inverse = lerp(1.0 / a, 1.0 / b, lambda);
  return inverse > 0.0 ? 1.0 / inverse : a;
}

}  // namespace

Scenario interpolate_worlds(const Scenario& easy, const Scenario& hard, double lambda) {
  if (!(lambda >= 0.0 && lambda <= 1.0)) {
    throw ScenarioError("difficulty ladder: lambda must be 0 .. 1, found " +
                        std::to_string(lambda));
  }
  Scenario s = easy;
  s.source = easy.source + " .. " + hard.source + " at " + std::to_string(lambda);
  BaseErrorModel& e = s.world.base_errors;
  const BaseErrorModel& a = easy.world.base_errors;
  const BaseErrorModel& b = hard.world.base_errors;
  e.start_position_sigma = lerp(a.start_position_sigma, b.start_position_sigma, lambda);
  e.heading_error_sigma = lerp(a.heading_error_sigma, b.heading_error_sigma, lambda);
  e.speed_scale_sigma = lerp(a.speed_scale_sigma, b.speed_scale_sigma, lambda);
  e.speed_jitter_sigma = lerp(a.speed_jitter_sigma, b.speed_jitter_sigma, lambda);
  e.speed_jitter_tau = lerp(a.speed_jitter_tau, b.speed_jitter_tau, lambda);
  e.heading_jitter_sigma = lerp(a.heading_jitter_sigma, b.heading_jitter_sigma, lambda);
  e.heading_jitter_tau = lerp(a.heading_jitter_tau, b.heading_jitter_tau, lambda);
  e.heading_walk_sigma = lerp(a.heading_walk_sigma, b.heading_walk_sigma, lambda);
  s.world.joint_offset_sigma =
      lerp(easy.world.joint_offset_sigma, hard.world.joint_offset_sigma, lambda);
  ArmDynamics& arm = s.world.arm;
  arm.acceleration = lerp(easy.world.arm.acceleration, hard.world.arm.acceleration, lambda);
  arm.max_speed = lerp_limit(easy.world.arm.max_speed, hard.world.arm.max_speed, lambda);
  arm.position_lag = lerp(easy.world.arm.position_lag, hard.world.arm.position_lag, lambda);
  s.world.arm_command_latency =
      lerp(easy.world.arm_command_latency, hard.world.arm_command_latency, lambda);
  s.world.artifact_roll = lerp(easy.world.artifact_roll, hard.world.artifact_roll, lambda);
  s.world.artifact_pitch = lerp(easy.world.artifact_pitch, hard.world.artifact_pitch, lambda);
  s.world.tube_tilt_sigma = lerp(easy.world.tube_tilt_sigma, hard.world.tube_tilt_sigma, lambda);
  return s;
}

}  // namespace fidseek::sim
