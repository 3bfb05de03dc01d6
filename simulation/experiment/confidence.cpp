#include "simulation/experiment/confidence.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace fidseek::sim {

double student_t_975(std::size_t dof) {
  if (dof == 0) {
    return std::numeric_limits<double>::infinity();
  }
  // dof 1..30: the table (6 decimals; Student's t, two-sided 95 %). The expansion below is 3.0
  // short at dof 1 and 0.023 at dof 3, so few-repetition intervals need the table.
  static constexpr std::array<double, 30> kTable{
      12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004,
      2.262157,  2.228139, 2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905,
      2.109816,  2.100922, 2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899,
      2.059539,  2.055529, 2.051831, 2.048407, 2.045230, 2.042272};
  if (dof <= kTable.size()) {
    return kTable[dof - 1];
  }
  const double z = 1.959963984540054;
  const double z3 = z * z * z;
  const double z5 = z3 * z * z;
  const double z7 = z5 * z * z;
  const double n = static_cast<double>(dof);
  return z + (z3 + z) / (4.0 * n) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n) +
         (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n * n * n);
}

MeanInterval mean_interval(const std::vector<double>& values) {
  MeanInterval out;
  out.count = values.size();
  if (values.empty()) {
    return out;
  }
  double sum = 0.0;
  for (const double v : values) {
    sum += v;
  }
  out.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) {
    return out;
  }
  double squares = 0.0;
  for (const double v : values) {
    squares += (v - out.mean) * (v - out.mean);
  }
  const double n = static_cast<double>(values.size());
  const double sd = std::sqrt(squares / (n - 1.0));
  out.half_width = student_t_975(values.size() - 1) * sd / std::sqrt(n);
  return out;
}

namespace {

// The run's value, or false when it has none.
bool run_value(const RunResult& r, RunMetric metric, double& value) {
  if (metric == RunMetric::kIntercepted) {
    value = r.intercepted;
    return true;
  }
  double sum = 0.0;
  int hits = 0;
  for (const FiducialOutcome& f : r.fiducials) {
    if (f.record.state == mission::FiducialState::kIntercepted) {
      sum += f.record.search_time;
      ++hits;
    }
  }
  if (hits == 0) {
    return false;
  }
  value = sum / hits;
  return true;
}

using PairKey = std::pair<long long, int>;  // speed in um/s, repetition

PairKey key_of(const RunResult& r) { return {std::llround(r.spec.speed * 1e6), r.spec.repetition}; }

}  // namespace

std::vector<double> run_values(const std::vector<RunResult>& results, mission::SearchMethod method,
                               RunMetric metric) {
  std::map<PairKey, double> ordered;
  for (const RunResult& r : results) {
    double v = 0.0;
    if (r.spec.method == method && run_value(r, metric, v)) {
      ordered[key_of(r)] = v;
    }
  }
  std::vector<double> values;
  values.reserve(ordered.size());
  for (const auto& [key, v] : ordered) {
    values.push_back(v);
  }
  return values;
}

MeanInterval paired_difference(const std::vector<RunResult>& results, mission::SearchMethod a,
                               mission::SearchMethod b, RunMetric metric) {
  return paired_difference(results, a, results, b, metric);
}

MeanInterval paired_difference(const std::vector<RunResult>& a_results, mission::SearchMethod a,
                               const std::vector<RunResult>& b_results, mission::SearchMethod b,
                               RunMetric metric) {
  std::map<PairKey, double> of_b;
  for (const RunResult& r : b_results) {
    double v = 0.0;
    if (r.spec.method == b && run_value(r, metric, v)) {
      of_b[key_of(r)] = v;
    }
  }
  std::vector<double> differences;
  for (const RunResult& r : a_results) {
    double v = 0.0;
    if (r.spec.method != a || !run_value(r, metric, v)) {
      continue;
    }
    const auto it = of_b.find(key_of(r));
    if (it != of_b.end()) {
      differences.push_back(v - it->second);
    }
  }
  return mean_interval(differences);
}

}  // namespace fidseek::sim
