#include "algorithms/search/constant_speed_motion.hpp"

#include <cmath>
#include <stdexcept>

namespace fidseek::search {

ConstantSpeedMotion::ConstantSpeedMotion(const ConstantSpeedParams& params)
    : params_(params), previous_(params.start) {
  const bool valid = params.start.allFinite() && params.reach_centre.allFinite() &&
                     std::isfinite(params.speed) && params.speed > 0.0 &&
                     std::isfinite(params.settle_time) && params.settle_time >= 0.0 &&
                     std::isfinite(params.reach_radius) && params.reach_radius >= 0.0;
  if (!valid) {
    throw std::invalid_argument(
        "ConstantSpeedMotion: speed must be > 0, settle time and reach radius >= 0, all finite");
  }
}

void ConstantSpeedMotion::begin() { previous_ = params_.start; }

MoveTime ConstantSpeedMotion::next(const Vec2& target) {
  if (!target.allFinite() || (target - params_.reach_centre).norm() > params_.reach_radius) {
    return MoveTime{false, 0.0};
  }
  const double seconds = (target - previous_).norm() / params_.speed + params_.settle_time;
  previous_ = target;
  return MoveTime{true, seconds};
}

}  // namespace fidseek::search
