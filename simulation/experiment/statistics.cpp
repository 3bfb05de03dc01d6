#include "simulation/experiment/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fidseek::sim {

namespace {

double quantile(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lower = static_cast<std::size_t>(std::floor(h));
  const std::size_t upper = std::min(lower + 1, sorted.size() - 1);
  return sorted[lower] + (h - static_cast<double>(lower)) * (sorted[upper] - sorted[lower]);
}

}  // namespace

Distribution describe(std::vector<double> values) {
  Distribution d;
  if (values.empty()) {
    return d;
  }
  std::sort(values.begin(), values.end());
  d.count = values.size();
  d.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(d.count);
  d.median = quantile(values, 0.5);
  d.q1 = quantile(values, 0.25);
  d.q3 = quantile(values, 0.75);
  d.min = values.front();
  d.max = values.back();
  return d;
}

}  // namespace fidseek::sim
