#include "simulation/cli/scenario_option.hpp"

#include <CLI/CLI.hpp>

namespace fidseek::sim::cli {

Scenario load_scenario_option(const std::string& path) {
  return path.empty() ? paper_scenario() : load_scenario(path);
}

mission::SearchMethod parse_method(const std::string& name) {
  if (name == "stochastic") {
    return mission::SearchMethod::kStochastic;
  }
  if (name == "spiral") {
    return mission::SearchMethod::kSpiral;
  }
  throw CLI::ValidationError("--method", "expected 'stochastic' or 'spiral', got '" + name + "'");
}

}  // namespace fidseek::sim::cli
