#include "simulation/emulators/pioneer/unicycle_base.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/common/angle.hpp"

namespace fidseek::sim {

namespace {

// Moves `current` towards `target`, speeding up at `accel` and slowing down at `decel`.
double ramp(double current, double target, double accel, double decel, double dt) {
  const bool speeding_up = std::abs(target) > std::abs(current) && target * current >= 0.0;
  const double step = (speeding_up ? accel : decel) * dt;
  if (target > current) {
    return std::min(target, current + step);
  }
  return std::max(target, current - step);
}

}  // namespace

void UnicycleBase::set_motors_enabled(bool on) {
  state_.motors_enabled = on;
  if (!on) {
    state_.v_m_s = 0.0;
    state_.w_rad_s = 0.0;
  }
}

void UnicycleBase::set_motion_limits(const BaseMotionLimits& limits) {
  limits_.max_v_m_s = std::min(limits.max_v_m_s, physical_.max_v_m_s);
  limits_.max_w_rad_s = std::min(limits.max_w_rad_s, physical_.max_w_rad_s);
  limits_.trans_accel_m_s2 = limits.trans_accel_m_s2;
  limits_.trans_decel_m_s2 = limits.trans_decel_m_s2;
  limits_.rot_accel_rad_s2 = limits.rot_accel_rad_s2;
  limits_.rot_decel_rad_s2 = limits.rot_decel_rad_s2;
}

void UnicycleBase::sonar_ranges_mm(std::array<std::uint16_t, kSonarCount>& out) const {
  fidseek::sim::sonar_ranges_mm(true_x_, true_y_, true_theta_, obstacles_.data(), obstacles_.size(),
                                out);
}

void UnicycleBase::emergency_stop() {
  state_.v_m_s = 0.0;
  state_.w_rad_s = 0.0;
  setpoint_ = BaseSetpoint{};
}

void UnicycleBase::reset_odometry() {
  state_.x_m = 0.0;
  state_.y_m = 0.0;
  state_.theta_rad = 0.0;
  if (setpoint_.rotation == BaseSetpoint::Rotation::kHeading) {
    setpoint_.heading_rad = 0.0;
  }
}

void UnicycleBase::advance(double dt_s) {
  while (dt_s > 0.0) {
    const double dt = std::min(dt_s, limits_.max_step_s);
    integrate(dt);
    dt_s -= dt;
  }
}

void UnicycleBase::integrate(double dt) {
  if (!state_.motors_enabled) {
    state_.v_m_s = 0.0;
    state_.w_rad_s = 0.0;
    return;
  }
  const double v_target = std::clamp(setpoint_.v_m_s, -limits_.max_v_m_s, limits_.max_v_m_s);
  double w_target = 0.0;
  if (setpoint_.rotation == BaseSetpoint::Rotation::kRate) {
    w_target = setpoint_.w_rad_s;
  } else {
    const double error = wrap_angle(setpoint_.heading_rad - state_.theta_rad);
    const double stoppable = std::sqrt(2.0 * limits_.rot_decel_rad_s2 * std::abs(error));
    w_target = std::clamp(limits_.heading_gain_per_s * error, -stoppable, stoppable);
  }
  w_target = std::clamp(w_target, -limits_.max_w_rad_s, limits_.max_w_rad_s);
  state_.v_m_s =
      ramp(state_.v_m_s, v_target, limits_.trans_accel_m_s2, limits_.trans_decel_m_s2, dt);
  state_.w_rad_s =
      ramp(state_.w_rad_s, w_target, limits_.rot_accel_rad_s2, limits_.rot_decel_rad_s2, dt);
  // Unicycle: x' = v cos(theta), y' = v sin(theta), theta' = w (midpoint heading).
  const double true_mid = true_theta_ + 0.5 * state_.w_rad_s * dt;
  true_x_ += state_.v_m_s * std::cos(true_mid) * dt;
  true_y_ += state_.v_m_s * std::sin(true_mid) * dt;
  true_theta_ = wrap_angle(true_theta_ + state_.w_rad_s * dt);
  const double mid = state_.theta_rad + 0.5 * state_.w_rad_s * dt;
  state_.x_m += state_.v_m_s * std::cos(mid) * dt;
  state_.y_m += state_.v_m_s * std::sin(mid) * dt;
  state_.theta_rad = wrap_angle(state_.theta_rad + state_.w_rad_s * dt);
}

}  // namespace fidseek::sim
