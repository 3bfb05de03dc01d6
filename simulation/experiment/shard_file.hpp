#pragma once
// A sweep shard's results, exactly: the file `fidseek-sim merge` reads to rebuild the unsharded
// sweep's CSV and summary byte for byte. The CSV rounds (4-6 decimals) and leaves out the
// retiming convergence, so the summary cannot be rebuilt from it; this file keeps every number
// the CSV and the summary use as a hexadecimal float (printf %a, read back bit-exact).
//
//   fidseek-sim shard v1
//   sweep <the sweep's identity: methods, speeds, repetitions, seed, ablations, scenario>
//   shard <K> <N> <jobs in the whole sweep>
//   run <job> <method> <speed> <repetition> <seed> <n_f> <sim time> <plans> <phase> <fiducials>
//       (<state> <t_i> <e_i> <true miss> <points> <plans>)... <plans>
//       (<iterations> <rmse>...)... end                                  (one line per run)
//
// Runs are appended and flushed as they finish; a shard stopped part-way leaves whole lines
// (plus at most one cut line, which the reader names), and merge says which jobs are missing.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "simulation/experiment/sweep.hpp"

namespace fidseek::sim {

// One line naming everything that decides a sweep's jobs and results: shards merge only with
// shards of the same sweep.
[[nodiscard]] std::string sweep_identity(const SweepSpec& spec, const std::string& scenario);

void write_shard_header(std::ostream& out, const std::string& identity, const SweepShard& shard,
                        std::size_t jobs);
// One run as one line (written with one call, so a kill leaves whole lines).
[[nodiscard]] std::string shard_run_line(std::size_t job, const RunResult& run);

struct ShardRun {
  std::size_t job = 0;
  RunResult result;
};

struct ShardFile {
  std::string path;
  std::string identity;
  SweepShard shard;
  std::size_t jobs = 0;
  std::vector<ShardRun> runs;
};

// Throws std::runtime_error "path:line: what is wrong".
[[nodiscard]] ShardFile read_shard_file(const std::string& path);

// The unsharded sweep's results in job order, from all N shards of one sweep. Throws
// std::runtime_error naming what does not fit: another sweep, a shard missing or given twice,
// a job missing (with the shard that should hold it), a job outside its shard.
[[nodiscard]] std::vector<RunResult> merge_shards(const std::vector<ShardFile>& shards);

}  // namespace fidseek::sim
