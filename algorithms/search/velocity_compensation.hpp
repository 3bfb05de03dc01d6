#pragma once
// Base-velocity compensation (paper eq. 7, with the sign and the time DESIGN.md settles).
//
// A search point s_k is where the fiducial is relative to the base at the plan's start t0
// (base frame B(t0), ground plane). The arm reaches it at T_k = t0 + sum_{j<=k} delta_j, and by
// then the base has moved. With the base translating at constant velocity v_b (expressed in
// B(t0)) and constant heading, B(T_k) is B(t0) shifted by v_b (T_k - t0). The fiducial is fixed
// in the world, so in B(T_k) it sits at
//
//   s_hat_k = s_k - v_b (T_k - t0)
//
// which is where the arm, riding on the base, must be commanded. (The paper's eq. 7 writes
// s_k + v_b delta_k: its sign follows the opposite convention for v_b, and delta_k there must be
// the cumulative time since t0, not the last segment, for the point to stay fixed in the world.)

#include "algorithms/common/geometry.hpp"
#include "algorithms/common/tool_aim.hpp"

namespace fidseek::search {

// s_hat = s - v_b * elapsed, elapsed = T_k - t0 in seconds.
[[nodiscard]] Vec2 compensate_base_motion(const Vec2& point, const Vec2& base_velocity,
                                          double elapsed);
// A tilted point: its ground crossing moves, its lean does not (the base does not turn it).
[[nodiscard]] inline ToolAim compensate_base_motion(const ToolAim& point, const Vec2& base_velocity,
                                                    double elapsed) {
  return ToolAim{compensate_base_motion(point.ground, base_velocity, elapsed), point.lean};
}

}  // namespace fidseek::search
