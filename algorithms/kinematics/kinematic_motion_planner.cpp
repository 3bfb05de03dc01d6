#include "algorithms/kinematics/kinematic_motion_planner.hpp"

#include <cmath>
#include <stdexcept>

namespace fidseek::kinematics {

KinematicMotionPlanner::KinematicMotionPlanner(const ArmConfig& arm, const PlannerConfig& config)
    : ik_(arm, config.ik), config_(config) {
  if (!std::isfinite(config.search_height) || !(config.settle_time >= 0.0) ||
      !std::isfinite(config.settle_time)) {
    throw std::invalid_argument("planner search height or settle time out of range");
  }
  const Vec3 ahead = base_to_arm(arm.mount, Vec3(arm.mount.x, arm.mount.y + 0.25, 0.0));
  start_ = ik_.ready_seed(ahead);
  current_ = start_;
}

void KinematicMotionPlanner::set_start(const JointVector& joints_at_t0) {
  const ArmConfig& arm = ik_.config();
  start_ = joints_at_t0.cwiseMax(arm.lower_limit).cwiseMin(arm.upper_limit);
  current_ = start_;
  last_move_ = SynchronizedMove();
}

void KinematicMotionPlanner::begin() {
  current_ = start_;
  last_move_ = SynchronizedMove();
}

Vec3 KinematicMotionPlanner::tool_target(const Vec2& target_base) const {
  return Vec3(target_base.x(), target_base.y(), config_.search_height);
}

Vec3 KinematicMotionPlanner::tool_target(const ToolAim& target_base) const {
  const Vec2 tool = target_base.ground + config_.search_height * target_base.lean;
  return Vec3(tool.x(), tool.y(), config_.search_height);
}

MoveTime KinematicMotionPlanner::next(const Vec2& target_base) {
  const Vec3 target_arm = base_to_arm(ik_.config().mount, tool_target(target_base));
  return move_to(target_base, target_arm, nullptr);
}

MoveTime KinematicMotionPlanner::next(const ToolAim& target_base) {
  const MountPose& mount = ik_.config().mount;
  const Vec3 tool = tool_target(target_base);
  const Vec3 axis_base = beam_axis(target_base.lean);
  const Vec3 axis_arm = base_to_arm_direction(mount, axis_base);
  return move_to(Vec2(tool.x(), tool.y()), base_to_arm(mount, tool), &axis_arm);
}

MoveTime KinematicMotionPlanner::move_to(const Vec2& tool_xy, const Vec3& target_arm,
                                         const Vec3* axis_arm) {
  const ArmConfig& arm = ik_.config();
  if (config_.reach.valid && !within_reach(config_.reach, arm.mount, tool_xy)) {
    last_ik_ = IkResult{};
    last_ik_.status = IkStatus::kOutOfReach;
    last_ik_.joints = current_;
    last_move_ = SynchronizedMove();
    return MoveTime{false, 0.0};
  }
  const auto solve = [&](const JointVector& seed) {
    return axis_arm == nullptr ? ik_.solve(target_arm, seed)
                               : ik_.solve(target_arm, *axis_arm, seed);
  };
  last_ik_ = solve(current_);
  if (!last_ik_.ok() && last_ik_.status != IkStatus::kOutOfReach) {
    last_ik_ = solve(ik_.ready_seed(target_arm));
  }
  if (!last_ik_.ok()) {
    last_move_ = SynchronizedMove();
    return MoveTime{false, 0.0};
  }
  last_move_ = SynchronizedMove(current_, last_ik_.joints, arm.max_speed, arm.max_accel);
  current_ = last_ik_.joints;
  return MoveTime{true, last_move_.duration() + config_.settle_time};
}

}  // namespace fidseek::kinematics
