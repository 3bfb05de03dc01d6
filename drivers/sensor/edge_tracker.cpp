#include "drivers/sensor/edge_tracker.hpp"

#include <stdexcept>

namespace fidseek::drivers {

EdgeTracker::EdgeTracker(double stuck_after_s) : stuck_after_s_(stuck_after_s) {
  // Written so that NaN fails too.
  if (!(stuck_after_s > 0.0)) {
    throw std::invalid_argument("sensor: the stuck-sensor bound must be a positive duration");
  }
}

void EdgeTracker::reset(bool active, double now_s, std::uint32_t last_sequence) {
  active_ = active;
  // The line may have been active for a while before we looked; counting from now errs towards
  // reporting "stuck" late rather than early.
  active_since_s_ = now_s;
  last_sequence_ = last_sequence;
}

std::uint32_t EdgeTracker::record(const SensorEdge& edge) {
  // Numbers wrap at 2^32: the distance is taken modulo 2^32, and a distance in the upper half
  // means the edge is not after the last one (a duplicate or a reordering).
  const std::uint32_t missing = edge.sequence - last_sequence_ - 1U;
  constexpr std::uint32_t kHalfRange = 0x80000000U;
  std::uint32_t lost = 0;
  if (missing >= kHalfRange) {
    ++out_of_order_;
  } else {
    lost = missing;
    lost_edges_ += missing;
    last_sequence_ = edge.sequence;
  }
  const bool now_active = active_after(edge.kind);
  if (now_active) {
    active_since_s_ = edge.time_s;
  }
  active_ = now_active;
  return lost;
}

double EdgeTracker::active_for(double now_s) const {
  if (!active_ || now_s < active_since_s_) {
    return 0.0;
  }
  return now_s - active_since_s_;
}

bool EdgeTracker::stuck(double now_s) const { return active_for(now_s) > stuck_after_s_; }

}  // namespace fidseek::drivers
