#pragma once
// The scenario an experiment command runs: the file given with --scenario, or the paper's.

#include <string>
#include <vector>

#include "algorithms/mission/mission_config.hpp"
#include "simulation/world/scenario.hpp"

namespace fidseek::sim::cli {

[[nodiscard]] Scenario load_scenario_option(const std::string& path);
// A method's name (mission::to_string); throws CLI::ValidationError otherwise.
[[nodiscard]] mission::SearchMethod parse_method(const std::string& name);
// Every method's name, for CLI::IsMember and help texts.
[[nodiscard]] std::vector<std::string> method_names();
// The tool-down methods' names: a sweep's default (the 6DOF ones are asked for by name, or run
// by `fidseek-sim tilt`).
[[nodiscard]] std::vector<std::string> tool_down_method_names();

}  // namespace fidseek::sim::cli
