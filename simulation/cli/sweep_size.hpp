#pragma once
// How many missions a sweep may start. Above kWarnMissions the sweep says how many and about
// how long they take, then runs; above kMaxMissions it refuses unless forced (a speed range of
// 1000 steps is 80,000 missions, about 23 minutes on this 2-core VM: more likely a typo than a
// study; a study that size is forced, or split with --shard).

#include <cstddef>
#include <ostream>

namespace fidseek::sim::cli {

inline constexpr std::size_t kWarnMissions = 5000;
inline constexpr std::size_t kMaxMissions = 50000;
// Wall time of one mission on one core (s): `time fidseek-sim sweep --threads 1 --repetitions 4`
// (paper.toml, 4 methods x 9 speeds x 4 repetitions = 144 missions) took 5.1 s wall (2.0 s
// user) on the 2-core VM shared with other builds. An estimate, stated as one.
inline constexpr double kSecondsPerMissionPerCore = 0.035;

// Rough wall time of `missions` on `threads` cores (s).
[[nodiscard]] double estimated_sweep_seconds(std::size_t missions, unsigned threads);

// Warns on `warn` (count, estimate) above kWarnMissions; above kMaxMissions without `force`
// throws CLI::ValidationError (exit 2) with the count, the estimate and the way out.
void check_sweep_size(std::size_t missions, std::size_t sweep_missions, unsigned threads,
                      bool force, std::ostream& warn);

}  // namespace fidseek::sim::cli
