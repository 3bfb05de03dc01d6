#pragma once
// The scenario an experiment command runs: the file given with --scenario, or the paper's.

#include <string>

#include "algorithms/mission/mission_config.hpp"
#include "simulation/world/scenario.hpp"

namespace fidseek::sim::cli {

[[nodiscard]] Scenario load_scenario_option(const std::string& path);
// "stochastic" or "spiral"; throws CLI::ValidationError otherwise.
[[nodiscard]] mission::SearchMethod parse_method(const std::string& name);

}  // namespace fidseek::sim::cli
