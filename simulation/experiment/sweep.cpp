#include "simulation/experiment/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace fidseek::sim {

namespace {

// A whole decimal number >= 1 (no sign, no spaces), or false.
bool parse_count(const std::string& text, std::size_t& value) {
  if (text.empty() || text.size() > 9 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  value = static_cast<std::size_t>(std::strtoul(text.c_str(), nullptr, 10));
  return true;
}

}  // namespace

SweepShard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  SweepShard shard;
  if (slash == std::string::npos || !parse_count(text.substr(0, slash), shard.index) ||
      !parse_count(text.substr(slash + 1), shard.count)) {
    throw std::invalid_argument("'" + text + "': expected K/N, two whole numbers, e.g. 2/8");
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw std::invalid_argument("'" + text +
                                "': K must be 1..N (K = " + std::to_string(shard.index) +
                                ", N = " + std::to_string(shard.count) + ")");
  }
  return shard;
}

SweepSpec sweep_from_scenario(const Scenario& scenario) {
  SweepSpec spec;
  // The tool-down methods: the 6DOF ones only where tubes lean (tilt_study.hpp).
  spec.methods.assign(std::begin(mission::kToolDownSearchMethods),
                      std::end(mission::kToolDownSearchMethods));
  spec.speeds = scenario.experiment.speeds;
  spec.repetitions = scenario.experiment.repetitions;
  spec.base_seed = scenario.experiment.seed;
  return spec;
}

std::vector<RunSpec> sweep_jobs(const SweepSpec& spec) {
  std::vector<RunSpec> jobs;
  for (const mission::SearchMethod method : spec.methods) {
    for (std::size_t s = 0; s < spec.speeds.size(); ++s) {
      for (int rep = 0; rep < spec.repetitions; ++rep) {
        jobs.push_back(RunSpec{method, spec.speeds[s], rep, run_seed(spec.base_seed, s, rep)});
      }
    }
  }
  return jobs;
}

std::vector<RunResult> run_sweep(const Scenario& scenario, const SweepSpec& spec,
                                 const SweepProgress& progress, const SweepSink& sink) {
  const std::vector<RunSpec> all = sweep_jobs(spec);
  std::vector<std::size_t> numbers;  // the shard's job numbers, ascending
  for (std::size_t j = 0; j < all.size(); ++j) {
    if (spec.shard.holds(j)) {
      numbers.push_back(j);
    }
  }
  const kinematics::ReachLimits reach = scenario_reach(scenario);
  std::vector<RunResult> results(numbers.size());
  std::vector<char> finished(numbers.size(), 0);
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::size_t handed_on = 0;  // results[0 .. handed_on) went to the sink
  std::mutex progress_mutex;
  std::exception_ptr failure;

  const auto fail = [&] {  // called with progress_mutex held
    if (!failure) {
      failure = std::current_exception();
    }
    next = numbers.size();
  };
  const auto worker = [&] {
    for (std::size_t i = next++; i < numbers.size(); i = next++) {
      RunResult result;
      try {
        result = run_mission(scenario, all[numbers[i]], reach, spec.run);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        fail();
        return;
      }
      const std::lock_guard<std::mutex> lock(progress_mutex);
      if (failure) {
        return;
      }
      results[i] = std::move(result);
      finished[i] = 1;
      ++done;
      try {
        // Hand on the finished prefix: a sink writing rows keeps them in job order.
        while (handed_on < numbers.size() && finished[handed_on] != 0) {
          if (sink) {
            sink(numbers[handed_on], results[handed_on]);
          }
          ++handed_on;
        }
        if (progress) {
          progress(done, numbers.size());
        }
      } catch (...) {
        fail();
        return;
      }
    }
  };
  unsigned threads = spec.threads != 0 ? spec.threads : std::thread::hardware_concurrency();
  threads = std::max(1U, std::min<unsigned>(threads, static_cast<unsigned>(numbers.size())));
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
