#pragma once
// Quantiles of a non-negative quantity (the loop's jitter) from a fixed-size histogram, so the
// control loop can report p50 / p99 without keeping samples or allocating.
//
//   QuantileHistogram<5000> h(10e-6);   // 5000 bins of 10 us: 0 .. 50 ms, exact above
//   h.add(0.00042);
//   h.quantile(0.99);                   // s
//
// Bin k holds x in [k w, (k + 1) w); x >= N w goes to an overflow count (its exact maximum is
// kept). quantile(q) is the nearest-rank quantile (the ceil(q n)-th smallest sample, Hyndman &
// Fan 1996 definition 1) rounded UP to its bin's upper edge, so it never understates: the true
// value lies in (result - w, result]. Above the histogram's range, and whenever the upper edge
// passes the largest sample, the result is the exact maximum. q = 1 is the maximum.
//
// Why a histogram and not the P^2 estimator (Jain & Chlamtac 1985): P^2 has no error bound on
// the tail of a distribution with rare large outliers, which is exactly what jitter is; the
// histogram's error is at most one bin width by construction. 5000 x 4 bytes is small.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace fidseek::firmware {

template <std::size_t Bins>
class QuantileHistogram {
 public:
  explicit QuantileHistogram(double bin_width) : width_(bin_width) {}

  // Negative values count as 0 (a deviation is |x|; the caller takes the absolute value).
  void add(double x) {
    x = x > 0.0 ? x : 0.0;
    const double k = std::floor(x / width_);
    if (k < static_cast<double>(Bins)) {
      ++bins_[static_cast<std::size_t>(k)];
    } else {
      ++overflow_;
    }
    max_ = count_ == 0 ? x : (x > max_ ? x : max_);
    ++count_;
  }

  void reset() {
    bins_.fill(0);
    overflow_ = 0;
    count_ = 0;
    max_ = 0.0;
  }

  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] std::uint64_t overflow() const { return overflow_; }
  [[nodiscard]] double max() const { return max_; }
  [[nodiscard]] double bin_width() const { return width_; }
  [[nodiscard]] double range() const { return width_ * static_cast<double>(Bins); }

  // 0 when empty; q is clamped to (0, 1].
  [[nodiscard]] double quantile(double q) const {
    if (count_ == 0) {
      return 0.0;
    }
    q = q > 1.0 ? 1.0 : q;
    // rank = ceil(q n), at least 1.
    auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
    rank = rank < 1 ? 1 : rank;
    std::uint64_t seen = 0;
    for (std::size_t k = 0; k < Bins; ++k) {
      seen += bins_[k];
      if (seen >= rank) {
        const double upper = width_ * static_cast<double>(k + 1);
        return upper < max_ ? upper : max_;
      }
    }
    return max_;  // in the overflow: the exact maximum is the only bound kept
  }

 private:
  double width_;
  std::array<std::uint32_t, Bins> bins_{};
  std::uint64_t overflow_ = 0;
  std::uint64_t count_ = 0;
  double max_ = 0.0;
};

}  // namespace fidseek::firmware
