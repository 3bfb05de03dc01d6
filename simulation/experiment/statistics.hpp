#pragma once
// The distribution figures the paper's box plots show (fig. 4): mean, median, quartiles, min,
// max.

#include <cstddef>
#include <vector>

namespace fidseek::sim {

struct Distribution {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;
  double q1 = 0.0;  // first quartile
  double q3 = 0.0;  // third quartile
  double min = 0.0;
  double max = 0.0;
};

// Quartiles by linear interpolation between order statistics (type 7 of Hyndman and Fan 1996,
// the default of R and NumPy): q(p) = x[floor(h)] + (h - floor(h)) (x[floor(h)+1] - x[floor(h)])
// with h = (n - 1) p over the sorted values. All zero for an empty sample.
[[nodiscard]] Distribution describe(std::vector<double> values);

}  // namespace fidseek::sim
