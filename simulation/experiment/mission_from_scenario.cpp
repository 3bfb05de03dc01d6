#include "simulation/experiment/mission_from_scenario.hpp"

#include "simulation/world/cyton_tool_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace fidseek::sim {

mission::MissionConfig mission_config_from_scenario(const Scenario& scenario,
                                                    mission::SearchMethod method, double speed,
                                                    std::uint64_t sampler_seed) {
  mission::MissionConfig config;
  config.method = method;
  for (const Vec2& p : scenario.world.fiducials) {
    static_cast<void>(config.fiducials.push_back(p));  // both capacities are 16
  }
  config.base_speed = speed;
  config.base_heading = scenario.experiment.heading;
  config.start_position = scenario.world.nominal_start.position;
  // The estimator knows what the robot's configuration says ([robot]), never the world's
  // error sizes.
  const RobotKnowledge& robot = scenario.robot;
  config.start_position_sigma = robot.start_position_sigma;
  config.start_velocity_sigma = std::max(1e-4, robot.start_velocity_fraction * std::abs(speed));
  config.bayesian.speed_scale_sigma = robot.speed_scale_sigma;
  config.bayesian.heading_sigma = robot.heading_sigma;
  config.bayesian.aim_sigma = robot.aim_sigma;
  config.bayesian.filter.per_metre.position = robot.position_noise_per_m;
  config.bayesian.filter.per_metre.velocity = robot.velocity_noise_per_m;
  config.bayesian.search.detection_probability = robot.detection_probability;
  // The detection radius from the data sheets: a vertical beam fires within c = R - r_b of the
  // tube's axis; a beam tilted by alpha must pass both ends, H apart, which narrows the band by
  // H tan(alpha) / 2 on each side; the planner takes a 2-sigma tilt.
  const double tilt = 2.0 * robot.tool_tilt_sigma;
  config.bayesian.search.detection_radius = 0.5 * scenario.world.collimator.inner_diameter -
                                            scenario.world.beam.radius -
                                            0.5 * scenario.world.collimator.height * std::tan(tilt);
  // Where a hit puts the beam (BayesianConfig::kHitSigma): c / sqrt(2), c = R - r_b.
  config.bayesian.filter.measurement_noise = mission::BayesianConfig::hit_noise(
      (0.5 * scenario.world.collimator.inner_diameter - scenario.world.beam.radius) /
      std::sqrt(2.0));
  config.bayesian.search.settle_time = scenario.arm.settle_time;
  // The 6DOF methods' lean prior: the robot's figure for the tubes, H from the drawing.
  config.tilt.lean.sigma = std::tan(robot.tube_tilt_sigma);
  config.tilt.lean.tube_height = scenario.world.collimator.height;
  // The ordering's move-time estimate: the planner's joint limits on a 0.25 m lever (the
  // Cyton's shoulder-to-tool distance at the search height is 0.2 to 0.35 m).
  config.bayesian.search.tool_speed = 0.25 * scenario.arm.joint_speed;
  config.bayesian.search.tool_acceleration = 0.25 * scenario.arm.joint_acceleration;
  config.filter.process_noise = scenario.search.process_noise.asDiagonal();
  config.filter.measurement_noise = scenario.search.observation_noise.asDiagonal();
  config.grid_pitch = scenario.search.grid_pitch;
  config.spiral.outer_radius = scenario.search.spiral_radius;
  config.spiral.angle_step = scenario.search.spiral_angle_step;
  config.spiral.pitch = scenario.search.spiral_pitch;
  config.retiming.iterations = static_cast<std::size_t>(scenario.search.planning_iterations);
  config.arm = arm_config(scenario);  // the same arm the world moves
  config.planner.search_height = scenario.arm.search_height;
  config.planner.settle_time = scenario.arm.settle_time;
  config.seed = sampler_seed;
  return config;
}

}  // namespace fidseek::sim
