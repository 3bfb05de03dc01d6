#pragma once
// World time against the host's CLOCK_MONOTONIC, the clock the firmware stamps sensor edges
// with: world time 0 is the instant `epoch_ns`, and the world is advanced by the monotonic
// time that passed, so an edge at world time t happened at epoch_ns + t (rounded to 1 ns).

#include <cmath>
#include <cstdint>

namespace fidseek::sim::sil {

class WorldClock {
 public:
  explicit WorldClock(std::uint64_t epoch_ns) : epoch_ns_(epoch_ns), last_ns_(epoch_ns) {}

  // Seconds to advance the world to reach `now_ns` (0 when the clock has not moved on), and
  // marks `now_ns` as reached.
  [[nodiscard]] double advance_to(std::uint64_t now_ns) {
    if (now_ns <= last_ns_) {
      return 0.0;
    }
    const double dt = 1e-9 * static_cast<double>(now_ns - last_ns_);
    last_ns_ = now_ns;
    return dt;
  }

  // CLOCK_MONOTONIC instant (ns) of world time t (s, >= 0).
  [[nodiscard]] std::uint64_t monotonic_ns(double world_time_s) const {
    const double offset = std::round(world_time_s * 1e9);
    return epoch_ns_ + (offset > 0.0 ? static_cast<std::uint64_t>(offset) : 0U);
  }

  [[nodiscard]] std::uint64_t epoch_ns() const { return epoch_ns_; }

 private:
  std::uint64_t epoch_ns_;
  std::uint64_t last_ns_;
};

}  // namespace fidseek::sim::sil
