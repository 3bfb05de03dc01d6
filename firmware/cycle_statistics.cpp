#include "firmware/cycle_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace fidseek::firmware {

void RunningStatistics::add(double x) {
  // Welford (1962): numerically stable running mean and sum of squared deviations.
  ++count_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(count_);
  m2_ += delta * (x - mean_);
  if (count_ == 1) {
    min_ = x;
    max_ = x;
  } else {
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
  last_ = x;
}

double RunningStatistics::variance() const {
  return count_ == 0 ? 0.0 : m2_ / static_cast<double>(count_);
}

double RunningStatistics::stddev() const { return std::sqrt(variance()); }

void CycleStatistics::record(double scheduled_s, double woke_s, double done_s) {
  if (cycles_ > 0) {
    period_.add(woke_s - previous_woke_);
    jitter_.add(std::abs(period_.last() - nominal_));
  }
  previous_woke_ = woke_s;
  latency_.add(woke_s - scheduled_s);
  work_.add(done_s - woke_s);
  if (done_s > scheduled_s + nominal_) {
    ++overruns_;
  }
  ++cycles_;
}

double CycleStatistics::jitter_rms() const {
  if (period_.count() == 0) {
    return 0.0;
  }
  const double bias = period_.mean() - nominal_;
  return std::sqrt(period_.variance() + bias * bias);
}

double CycleStatistics::jitter_max() const {
  if (period_.count() == 0) {
    return 0.0;
  }
  return std::max(period_.max() - nominal_, nominal_ - period_.min());
}

}  // namespace fidseek::firmware
