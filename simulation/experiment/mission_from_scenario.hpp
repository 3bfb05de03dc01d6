#pragma once
// Builds the mission's configuration (what the robot is told) from a scenario (what the world
// is): the fiducials' nominal positions, the commanded base motion, the method's parameters.

#include <cstdint>

#include "algorithms/mission/mission_config.hpp"
#include "simulation/world/scenario.hpp"

namespace fidseek::sim {

[[nodiscard]] mission::MissionConfig mission_config_from_scenario(const Scenario& scenario,
                                                                  mission::SearchMethod method,
                                                                  double speed,
                                                                  std::uint64_t sampler_seed);

}  // namespace fidseek::sim
