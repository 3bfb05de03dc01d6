#include "simulation/sil/world_link.hpp"

#include <cmath>

#include "algorithms/common/angle.hpp"

namespace fidseek::sim::sil {

WorldLink::WorldLink(const WorldConfig& config, const ToolKinematics& kinematics,
                     std::uint64_t seed)
    : world_(config, kinematics, seed), origin_(world_.odometry()) {}

void WorldLink::set_motors_enabled(bool on) {
  const std::lock_guard<std::mutex> lock(mutex_);
  motors_enabled_ = on;
}

void WorldLink::set_base_setpoint(const BaseSetpoint& setpoint) {
  const std::lock_guard<std::mutex> lock(mutex_);
  setpoint_ = setpoint;
}

void WorldLink::emergency_stop() {
  const std::lock_guard<std::mutex> lock(mutex_);
  setpoint_ = BaseSetpoint{};
  apply_base_command(0.0);  // the stop reaches the world now, not at the next step
}

void WorldLink::reset_odometry() {
  const std::lock_guard<std::mutex> lock(mutex_);
  origin_ = world_.odometry();
  if (setpoint_.rotation == BaseSetpoint::Rotation::kHeading) {
    setpoint_.heading_rad = 0.0;  // as the controller does: HEAD 0 is the new forward
  }
}

BaseModelState WorldLink::base_state() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return base_state_locked();
}

BaseModelState WorldLink::base_state_locked() const {
  // Odometry seen from the origin: p_o = R(-theta_0) (p - p_0), theta_o = theta - theta_0.
  const BasePose& odometry = world_.odometry();
  const double c = std::cos(origin_.heading);
  const double s = std::sin(origin_.heading);
  const Vec2 d = odometry.position - origin_.position;
  BaseModelState state;
  state.x_m = c * d.x() + s * d.y();
  state.y_m = -s * d.x() + c * d.y();
  state.theta_rad = wrap_angle(odometry.heading - origin_.heading);
  state.v_m_s = world_.wheel_speed();
  state.w_rad_s = turn_rate_;
  state.motors_enabled = motors_enabled_;
  return state;
}

void WorldLink::apply_base_command(double dt) {
  const double heading_now = world_.odometry().heading;
  if (!motors_enabled_) {
    world_.command_base(0.0, heading_now);  // motors off: brake, keep the heading
    return;
  }
  if (setpoint_.rotation == BaseSetpoint::Rotation::kHeading) {
    world_.command_base(setpoint_.v_m_s, origin_.heading + setpoint_.heading_rad);
  } else {
    world_.command_base(setpoint_.v_m_s, heading_now + setpoint_.w_rad_s * dt);
  }
}

void WorldLink::command_arm(const JointVector& goal, const JointVector& speed) {
  const std::lock_guard<std::mutex> lock(mutex_);
  world_.command_arm(goal, speed);
}

ArmState WorldLink::arm_state() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  ArmState state;
  state.position = world_.joints();
  state.velocity = world_.joint_velocities();
  return state;
}

StepResult WorldLink::advance(double dt) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const double heading_before = world_.odometry().heading;
  apply_base_command(dt);
  StepResult result = world_.step(dt);
  if (result.status != StepStatus::kBadDuration) {
    turn_rate_ = wrap_angle(world_.odometry().heading - heading_before) / dt;
  }
  return result;
}

WorldBaseStatus WorldLink::status() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  WorldBaseStatus status;
  status.time = world_.time();
  status.base = base_state_locked();
  status.setpoint = setpoint_;
  status.true_pose = world_.true_base_pose();
  status.sensor_output = world_.sensor_output();
  return status;
}

}  // namespace fidseek::sim::sil
