#pragma once
// Methods x speeds x repetitions, run on all cores, results in a deterministic order whatever
// the thread count, and handed on in that order as they finish (so a CSV can be streamed).
//
// Jobs are numbered in the unsharded order (method, then speed, then repetition). A shard K/N
// runs the jobs j with j mod N == K - 1: the R repetitions of each (method, speed) are dealt
// round-robin, each group starting where the one before stopped, so every shard gets floor or
// ceil of R / N of every group (a mission's cost is set by its speed: the shards' costs match
// as their mixes do) and the shards' sizes differ by at most one. When R < N a group reaches
// only R shards, the next group the R after them (mod N): the mix is then even over all the
// groups together, not within each. The N shards together run each job exactly once, with
// the seed the unsharded sweep gives it (run_seed).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "simulation/experiment/mission_run.hpp"

namespace fidseek::sim {

// The K-th of N slices of a sweep, 1 <= K <= N.
struct SweepShard {
  std::size_t index = 1;  // K
  std::size_t count = 1;  // N

  [[nodiscard]] bool holds(std::size_t job) const { return job % count == index - 1; }
  // How many of `jobs` jobs this shard runs.
  [[nodiscard]] std::size_t size(std::size_t jobs) const {
    return jobs / count + (jobs % count > index - 1 ? 1 : 0);
  }
};

// "K/N" -> the shard. Throws std::invalid_argument saying what is wrong ("3/2: K must be
// 1..N (K = 3, N = 2)").
[[nodiscard]] SweepShard parse_shard(const std::string& text);

struct SweepSpec {
  std::vector<mission::SearchMethod> methods;
  std::vector<double> speeds;  // m/s
  int repetitions = 10;
  std::uint64_t base_seed = 1;
  unsigned threads = 0;  // 0: one per core
  SweepShard shard;      // 1/1: every job
  RunOptions run;
};

// The scenario's experiment plan with both methods.
[[nodiscard]] SweepSpec sweep_from_scenario(const Scenario& scenario);

// Every job of the unsharded sweep, in order (index = job number).
[[nodiscard]] std::vector<RunSpec> sweep_jobs(const SweepSpec& spec);

// Progress: runs finished so far and in all (called from worker threads, serialised).
using SweepProgress = std::function<void(std::size_t done, std::size_t total)>;
// Each result with its job number, in job order, as soon as it and every job before it in the
// shard have finished (called from worker threads, serialised). An exception it throws stops
// the sweep and is rethrown by run_sweep.
using SweepSink = std::function<void(std::size_t job, const RunResult& result)>;

// Runs the shard's jobs (all of them for 1/1); results in job order.
[[nodiscard]] std::vector<RunResult> run_sweep(const Scenario& scenario, const SweepSpec& spec,
                                               const SweepProgress& progress = SweepProgress{},
                                               const SweepSink& sink = SweepSink{});

}  // namespace fidseek::sim
