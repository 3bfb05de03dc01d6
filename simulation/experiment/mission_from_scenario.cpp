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
  config.start_position_sigma = scenario.world.base_errors.start_position_sigma;
  // The velocity prior: the commanded speed is known up to the per-run speed-scale error.
  config.start_velocity_sigma =
      std::max(1e-4, scenario.world.base_errors.speed_scale_sigma * std::abs(speed));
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
