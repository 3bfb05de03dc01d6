#pragma once
// Methods x speeds x repetitions, run on all cores, results in a deterministic order whatever
// the thread count.

#include <cstddef>
#include <functional>
#include <vector>

#include "simulation/experiment/mission_run.hpp"

namespace fidseek::sim {

struct SweepSpec {
  std::vector<mission::SearchMethod> methods;
  std::vector<double> speeds;  // m/s
  int repetitions = 10;
  std::uint64_t base_seed = 1;
  unsigned threads = 0;  // 0: one per core
  RunOptions run;
};

// The scenario's experiment plan with both methods.
[[nodiscard]] SweepSpec sweep_from_scenario(const Scenario& scenario);

// Progress: runs finished so far and in all (called from worker threads, serialised).
using SweepProgress = std::function<void(std::size_t done, std::size_t total)>;

// Runs every (method, speed, repetition); results ordered by method, then speed, then
// repetition.
[[nodiscard]] std::vector<RunResult> run_sweep(const Scenario& scenario, const SweepSpec& spec,
                                               const SweepProgress& progress = SweepProgress{});

}  // namespace fidseek::sim
