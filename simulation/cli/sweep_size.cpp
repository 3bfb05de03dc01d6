#include "simulation/cli/sweep_size.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <thread>

#include "simulation/experiment/report_files.hpp"

namespace fidseek::sim::cli {

namespace {

std::string duration_text(double seconds) {
  if (seconds < 120.0) {
    return fixed(seconds, 0) + " s";
  }
  if (seconds < 7200.0) {
    return fixed(seconds / 60.0, 0) + " min";
  }
  return fixed(seconds / 3600.0, 1) + " h";
}

}  // namespace

double estimated_sweep_seconds(std::size_t missions, unsigned threads) {
  const unsigned cores = std::max(1U, threads != 0 ? threads : std::thread::hardware_concurrency());
  return static_cast<double>(missions) * kSecondsPerMissionPerCore / static_cast<double>(cores);
}

void check_sweep_size(std::size_t missions, std::size_t sweep_missions, unsigned threads,
                      bool force, std::ostream& warn) {
  if (missions <= kWarnMissions) {
    return;
  }
  const unsigned cores = std::max(1U, threads != 0 ? threads : std::thread::hardware_concurrency());
  std::string what = std::to_string(missions) + " missions";
  if (sweep_missions != missions) {
    what += " (this shard's, of " + std::to_string(sweep_missions) + ")";
  }
  what += ", about " + duration_text(estimated_sweep_seconds(missions, threads)) + " on " +
          std::to_string(cores) + (cores == 1 ? " core" : " cores") + " at ~" +
          fixed(kSecondsPerMissionPerCore, 3) + " s per mission per core";
  if (missions > kMaxMissions && !force) {
    throw CLI::ValidationError("sweep", what + ": more than " + std::to_string(kMaxMissions) +
                                            "; check --speeds/--repetitions and the scenario's "
                                            "speed range, split it with --shard K/N, or pass "
                                            "--force");
  }
  warn << "fidseek-sim sweep: warning: " << what << " (more than " << kWarnMissions << ")\n";
}

}  // namespace fidseek::sim::cli
