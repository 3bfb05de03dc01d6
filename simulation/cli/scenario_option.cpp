#include "simulation/cli/scenario_option.hpp"

#include <CLI/CLI.hpp>

namespace fidseek::sim::cli {

Scenario load_scenario_option(const std::string& path) {
  return path.empty() ? paper_scenario() : load_scenario(path);
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const mission::SearchMethod m : mission::kAllSearchMethods) {
    names.emplace_back(mission::to_string(m));
  }
  return names;
}

std::vector<std::string> tool_down_method_names() {
  std::vector<std::string> names;
  for (const mission::SearchMethod m : mission::kToolDownSearchMethods) {
    names.emplace_back(mission::to_string(m));
  }
  return names;
}

mission::SearchMethod parse_method(const std::string& name) {
  mission::SearchMethod method = mission::SearchMethod::kStochastic;
  if (!mission::parse_search_method(name.c_str(), method)) {
    std::string expected;
    for (const std::string& n : method_names()) {
      expected += (expected.empty() ? "" : ", ") + n;
    }
    throw CLI::ValidationError("--method", "expected one of " + expected + ", got '" + name + "'");
  }
  return method;
}

}  // namespace fidseek::sim::cli
