#pragma once
// The bookkeeping both sensor inputs share, kept pure so it is tested without a device: the line
// level after each edge, sequence gaps (lost edges), and the stuck-sensor bound.
//
// Stuck bound: with the base moving at 1..3 cm/s past a 12.7 mm collimator opening, a beam that
// is truly on a reflector stays on it for about 1.3 s at most (12.7 mm / 1 cm/s) even with the
// arm holding still, so a line active for several seconds is a sensor stuck on (or aimed at a
// stray reflector), not a hit. The bound is a parameter; kDefaultStuckAfterS leaves a margin of
// almost 4x over the slowest pass.

#include <cstdint>

#include "drivers/sensor/sensor_edge.hpp"

namespace fidseek::drivers {

inline constexpr double kDefaultStuckAfterS = 5.0;

class EdgeTracker {
 public:
  // `stuck_after_s` > 0 (infinity disables the check); throws std::invalid_argument otherwise
  // (configuration time).
  explicit EdgeTracker(double stuck_after_s = kDefaultStuckAfterS);

  // Starts over with a level read from the device (on open or on connect): `active` as of
  // `now_s`, and `last_sequence` the number of the last edge before it (0: none yet).
  void reset(bool active, double now_s, std::uint32_t last_sequence);

  // Takes the next edge and returns how many edges are missing just before it (0 normally).
  // An edge whose number is not after the last one is counted in out_of_order() instead.
  std::uint32_t record(const SensorEdge& edge);

  [[nodiscard]] bool active() const { return active_; }
  // How long the line has been active without a break as of now_s (0 when inactive).
  [[nodiscard]] double active_for(double now_s) const;
  // Active for longer than the bound.
  [[nodiscard]] bool stuck(double now_s) const;

  [[nodiscard]] double stuck_after_s() const { return stuck_after_s_; }
  [[nodiscard]] std::uint32_t last_sequence() const { return last_sequence_; }
  [[nodiscard]] std::uint64_t lost_edges() const { return lost_edges_; }
  [[nodiscard]] std::uint64_t out_of_order() const { return out_of_order_; }

 private:
  double stuck_after_s_;
  bool active_ = false;
  double active_since_s_ = 0.0;
  std::uint32_t last_sequence_ = 0;
  std::uint64_t lost_edges_ = 0;
  std::uint64_t out_of_order_ = 0;
};

}  // namespace fidseek::drivers
