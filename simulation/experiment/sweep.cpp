#include "simulation/experiment/sweep.hpp"

#include <atomic>
#include <exception>
#include <iterator>
#include <mutex>
#include <thread>

namespace fidseek::sim {

SweepSpec sweep_from_scenario(const Scenario& scenario) {
  SweepSpec spec;
  spec.methods.assign(std::begin(mission::kAllSearchMethods), std::end(mission::kAllSearchMethods));
  spec.speeds = scenario.experiment.speeds;
  spec.repetitions = scenario.experiment.repetitions;
  spec.base_seed = scenario.experiment.seed;
  return spec;
}

std::vector<RunResult> run_sweep(const Scenario& scenario, const SweepSpec& spec,
                                 const SweepProgress& progress) {
  std::vector<RunSpec> jobs;
  for (const mission::SearchMethod method : spec.methods) {
    for (std::size_t s = 0; s < spec.speeds.size(); ++s) {
      for (int rep = 0; rep < spec.repetitions; ++rep) {
        jobs.push_back(RunSpec{method, spec.speeds[s], rep, run_seed(spec.base_seed, s, rep)});
      }
    }
  }
  const kinematics::ReachLimits reach = scenario_reach(scenario);
  std::vector<RunResult> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress_mutex;
  std::exception_ptr failure;

  const auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      try {
        results[i] = run_mission(scenario, jobs[i], reach, spec.run);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        if (!failure) {
          failure = std::current_exception();
        }
        next = jobs.size();
        return;
      }
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress) {
        progress(done, jobs.size());
      }
    }
  };
  unsigned threads = spec.threads != 0 ? spec.threads : std::thread::hardware_concurrency();
  threads = std::max(1U, std::min<unsigned>(threads, static_cast<unsigned>(jobs.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) {
    pool.emplace_back(worker);
  }
  worker();
  for (std::thread& thread : pool) {
    thread.join();
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
  return results;
}

}  // namespace fidseek::sim
