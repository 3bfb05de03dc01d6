#pragma once
// What the control loop measures of itself every cycle (STYLE.md: "every call can tell its own
// cost"): the period between consecutive wake-ups, the wake-up latency (woke - scheduled), the
// work time of the cycle body, and deadline overruns. Fixed-size running statistics (Welford's
// update, no samples kept), so recording never allocates.
//
// Jitter is the period's deviation from the nominal period T:
//   jitter_rms = sqrt(mean((p_k - T)^2)) = sqrt(variance + (mean - T)^2)
//   jitter_max = max |p_k - T|
//   jitter_quantile(q): the q-quantile of |p_k - T| (p50, p99), from a fixed histogram of 10 us
//   bins up to 50 ms (quantile_histogram.hpp: never understated, at most one bin over)

#include <cstdint>

#include "firmware/quantile_histogram.hpp"

namespace fidseek::firmware {

class RunningStatistics {
 public:
  void add(double x);
  void reset() { *this = RunningStatistics{}; }
  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] double mean() const { return mean_; }
  // Population variance (divides by n): the spread of the samples seen, not an estimate.
  [[nodiscard]] double variance() const;
  [[nodiscard]] double stddev() const;
  [[nodiscard]] double min() const { return min_; }
  [[nodiscard]] double max() const { return max_; }
  [[nodiscard]] double last() const { return last_; }

 private:
  std::uint64_t count_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;  // sum of squared deviations from the running mean
  double min_ = 0.0;
  double max_ = 0.0;
  double last_ = 0.0;
};

class CycleStatistics {
 public:
  explicit CycleStatistics(double nominal_period_s) : nominal_(nominal_period_s) {}

  // One cycle: when it was due, when the loop woke up for it and when its work was done (s on
  // one monotonic clock). The first cycle gives no period (there is no previous wake-up).
  void record(double scheduled_s, double woke_s, double done_s);

  [[nodiscard]] double nominal_period() const { return nominal_; }
  [[nodiscard]] std::uint64_t cycles() const { return cycles_; }
  [[nodiscard]] const RunningStatistics& period() const { return period_; }
  [[nodiscard]] const RunningStatistics& latency() const { return latency_; }
  [[nodiscard]] const RunningStatistics& work() const { return work_; }
  // Cycles whose work ended after the next cycle was due.
  [[nodiscard]] std::uint64_t overruns() const { return overruns_; }
  [[nodiscard]] double jitter_rms() const;
  [[nodiscard]] double jitter_max() const;
  [[nodiscard]] double jitter_quantile(double q) const { return jitter_.quantile(q); }

  static constexpr double kJitterBinWidth = 10e-6;  // s
  static constexpr std::size_t kJitterBins = 5000;  // 0 .. 50 ms (exact maximum above)

 private:
  double nominal_;
  std::uint64_t cycles_ = 0;
  double previous_woke_ = 0.0;
  RunningStatistics period_;
  RunningStatistics latency_;
  RunningStatistics work_;
  std::uint64_t overruns_ = 0;
  QuantileHistogram<kJitterBins> jitter_{kJitterBinWidth};
};

}  // namespace fidseek::firmware
