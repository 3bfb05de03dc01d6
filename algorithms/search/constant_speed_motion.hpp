#pragma once
// A motion-time model (the seam of algorithms/common/motion_time.hpp) for a tool that moves in a
// straight line at constant speed c and then settles for tau:
//
//   delta_k = ||p_k - p_prev|| / c + tau,   reachable iff ||p_k - reach_centre|| <= r_max
//
// with p_prev the previous reachable point (the start point after begin()). Simple enough for
// closed-form tests and benchmarks, and a usable planner where the arm's joint motion is short.

#include "algorithms/common/geometry.hpp"
#include "algorithms/common/motion_time.hpp"
#include "algorithms/common/tool_aim.hpp"

namespace fidseek::search {

struct ConstantSpeedParams {
  Vec2 start = Vec2::Zero();         // tool position at t0, base frame, m
  double speed = 0.2;                // c, m/s
  double settle_time = 0.2;          // tau, s
  Vec2 reach_centre = Vec2::Zero();  // centre of the reachable disc, base frame, m
  double reach_radius = 0.5;         // r_max, m
};

class ConstantSpeedMotion {
 public:
  // Throws std::invalid_argument (configuration time) unless speed > 0, settle_time >= 0,
  // reach_radius >= 0 and all are finite.
  explicit ConstantSpeedMotion(const ConstantSpeedParams& params);

  void begin();
  [[nodiscard]] MoveTime next(const Vec2& target);
  // A tilted point moves to its ground crossing: this model has no wrist (the kinematic
  // planner times the turn).
  [[nodiscard]] MoveTime next(const ToolAim& target) { return next(target.ground); }

  [[nodiscard]] const ConstantSpeedParams& params() const { return params_; }

 private:
  ConstantSpeedParams params_;
  Vec2 previous_;
};

}  // namespace fidseek::search
