#pragma once
// 95 % confidence intervals of a mean, and of the paired difference between two methods run on
// the same worlds (same scenario, speed and repetition, so the same seed): the comparison the
// report makes between methods (DESIGN.md "paired seeds").

#include <cstddef>
#include <vector>

#include "simulation/experiment/mission_run.hpp"

namespace fidseek::sim {

struct MeanInterval {
  std::size_t count = 0;
  double mean = 0.0;
  double half_width = 0.0;  // mean +- half_width covers the true mean 95 % of the time
};

// t_{0.975, dof}: Student's t quantile, from the table for dof <= 30 and beyond by the
// Cornish-Fisher expansion about the normal quantile z = 1.959964 (Abramowitz and Stegun
// 26.7.5), within 2e-6 of the exact value there. Infinity for dof = 0.
[[nodiscard]] double student_t_975(std::size_t dof);

// mean +- t_{0.975, n-1} s / sqrt(n), s the sample standard deviation. Half width 0 for n < 2.
[[nodiscard]] MeanInterval mean_interval(const std::vector<double>& values);

// A per-run figure: n_f, or the mean search time of the run's intercepted fiducials.
enum class RunMetric { kIntercepted, kMeanSearchTime };

// Per-run values of `metric` for `method`, in (speed, repetition) order.
[[nodiscard]] std::vector<double> run_values(const std::vector<RunResult>& results,
                                             mission::SearchMethod method, RunMetric metric);

// a - b over the runs both methods made on the same (speed, repetition); runs without a value
// (no intercepted fiducial, for search time) drop out of the pair.
[[nodiscard]] MeanInterval paired_difference(const std::vector<RunResult>& results,
                                             mission::SearchMethod a, mission::SearchMethod b,
                                             RunMetric metric);
// The same across two sweeps whose (speed, repetition) give the same worlds (a scenario and
// its surveyed twin, tilt_study.hpp): method a's runs in a_results less method b's in b_results.
[[nodiscard]] MeanInterval paired_difference(const std::vector<RunResult>& a_results,
                                             mission::SearchMethod a,
                                             const std::vector<RunResult>& b_results,
                                             mission::SearchMethod b, RunMetric metric);

}  // namespace fidseek::sim
