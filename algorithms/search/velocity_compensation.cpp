#include "algorithms/search/velocity_compensation.hpp"

namespace fidseek::search {

Vec2 compensate_base_motion(const Vec2& point, const Vec2& base_velocity, double elapsed) {
  // eq. 7 (DESIGN.md): s_hat_k = s_k - v_b (T_k - t0)
  return point - base_velocity * elapsed;
}

}  // namespace fidseek::search
