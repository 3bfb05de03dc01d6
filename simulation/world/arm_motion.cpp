#include "simulation/world/arm_motion.hpp"

#include "simulation/world/ramp.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace fidseek::sim {

ArmMotion::ArmMotion(const ArmDynamics& dynamics, const JointVector& initial)
    : dynamics_(dynamics),
      profile_(initial.cwiseMax(dynamics.lower_limit).cwiseMin(dynamics.upper_limit)),
      position_(profile_),
      goal_(profile_) {}

void ArmMotion::command(const JointVector& goal, const JointVector& speed) {
  goal_ = goal.cwiseMax(dynamics_.lower_limit).cwiseMin(dynamics_.upper_limit);
  speed_ = speed.cwiseMin(dynamics_.max_speed);
}

bool ArmMotion::moving() const {
  for (std::size_t j = 0; j < kArmJoints; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    if (profile_velocity_(i) != 0.0 || profile_(i) != goal_(i) || position_(i) != profile_(i)) {
      return true;
    }
  }
  return false;
}

bool ArmMotion::step(double h) {
  bool moved = step_profile(h);
  if (!(dynamics_.position_lag > 0.0)) {
    velocity_ = profile_velocity_;
    position_ = profile_;
    return moved;
  }
  if (h != lag_step_) {
    lag_step_ = h;
    lag_gain_ = -std::expm1(-h / dynamics_.position_lag);
  }
  for (std::size_t j = 0; j < kArmJoints; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    const double gap = profile_(i) - position_(i);
    if (gap == 0.0) {
      velocity_(i) = 0.0;
      continue;
    }
    moved = true;
    const double advance = std::abs(gap) < kLagArrived ? gap : gap * lag_gain_;
    position_(i) += advance;
    velocity_(i) = advance / h;
  }
  return moved;
}

bool ArmMotion::step_profile(double h) {
  const double a = dynamics_.acceleration;
  bool moved = false;
  for (std::size_t j = 0; j < kArmJoints; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    double& q = profile_(i);
    double& w = profile_velocity_(i);
    if (!(speed_(i) > 0.0)) {
      // Hold: brake to rest wherever that ends.
      if (w != 0.0) {
        const Ramp brake = ramp_toward(w, 0.0, a, h);
        q += brake.integral;
        w = brake.end_value;
        moved = true;
      }
      continue;
    }
    const double goal = goal_(i);
    const double error = goal - q;
    if (error == 0.0 && w == 0.0) {
      continue;
    }
    moved = true;
    // Work toward the goal: e >= 0 is the distance left, u the speed toward the goal.
    const double toward = error > 0.0 || (error == 0.0 && w < 0.0) ? 1.0 : -1.0;
    const double e = toward * error;
    const double u = toward * w;
    // The fastest end-of-step speed from which the joint can still stop on the goal, braking
    // at a: u'^2 = 2 a (e - (u + u') h / 2), the positive root of
    // u'^2 + a h u' - 2 a (e - u h / 2) = 0.
    const double reserve = e - 0.5 * u * h;
    const double braking =
        reserve > 0.0 ? 0.5 * (-a * h + std::sqrt(a * a * h * h + 8.0 * a * reserve)) : 0.0;
    const double u_next = std::max(std::min({speed_(i), u + a * h, braking}), u - a * h);
    double advance = 0.0;
    if (u_next >= u) {
      // Speeding up to (or holding) the moving speed: exact integral with the kink.
      advance = ramp_toward(u, u_next, a, h).integral;
    } else {
      advance = 0.5 * (u + u_next) * h;
    }
    if (advance >= e || (u_next <= 0.0 && u > 0.0 && e - advance <= a * h * h)) {
      // Arrived (or would pass the goal): the servo stops on it.
      q = goal;
      w = 0.0;
    } else {
      q += toward * advance;
      w = toward * u_next;
    }
  }
  return moved;
}

}  // namespace fidseek::sim
