#pragma once
// The methods side by side in each world: n_f and t_i per run with their 95 % confidence
// intervals, and the paired differences between methods on the same worlds (same scenario,
// speed and repetition, so the same seed), as the markdown table of the paper report.

#include <ostream>
#include <string>
#include <vector>

#include "simulation/experiment/mission_run.hpp"

namespace fidseek::sim {

struct WorldRuns {
  std::string name;    // "paper", "hard", ...
  std::string source;  // scenario file
  std::vector<RunResult> results;
};

void write_method_comparison(std::ostream& out, const std::vector<WorldRuns>& worlds);

}  // namespace fidseek::sim
