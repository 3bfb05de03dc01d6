#include "algorithms/kinematics/arm_config.hpp"

#include <cmath>

namespace fidseek::kinematics {

namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

const char* check_arm_config(const ArmConfig& config) {
  for (const JointGeometry& joint : config.joints) {
    if (!finite(joint.origin) || !finite(joint.axis)) {
      return "joint origin or axis is not finite";
    }
    if (std::abs(joint.axis.norm() - 1.0) > 1e-9) {
      return "joint axis is not a unit vector";
    }
  }
  if (!finite(config.tool_offset)) {
    return "tool offset is not finite";
  }
  const MountPose& m = config.mount;
  if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.yaw) ||
      !std::isfinite(m.plate_height)) {
    return "mount pose is not finite";
  }
  if (!config.lower_limit.allFinite() || !config.upper_limit.allFinite()) {
    return "joint limits are not finite";
  }
  if ((config.lower_limit.array() >= config.upper_limit.array()).any()) {
    return "a joint's lower limit is not below its upper limit";
  }
  if (!config.max_speed.allFinite() || (config.max_speed.array() <= 0.0).any()) {
    return "joint speeds must be positive and finite";
  }
  if (!config.max_accel.allFinite() || (config.max_accel.array() <= 0.0).any()) {
    return "joint accelerations must be positive and finite";
  }
  return nullptr;
}

Vec3 base_to_arm(const MountPose& mount, const Vec3& p_base) {
  const Vec2 relative = Vec2(p_base.x() - mount.x, p_base.y() - mount.y);
  const Vec2 rotated = rotate(-mount.yaw, relative);
  return Vec3(rotated.x(), rotated.y(), p_base.z() - mount.plate_height);
}

Vec3 base_to_arm_direction(const MountPose& mount, const Vec3& d_base) {
  const Vec2 rotated = rotate(-mount.yaw, Vec2(d_base.x(), d_base.y()));
  return Vec3(rotated.x(), rotated.y(), d_base.z());
}

Vec3 arm_to_base(const MountPose& mount, const Vec3& p_arm) {
  const Vec2 rotated = rotate(mount.yaw, Vec2(p_arm.x(), p_arm.y()));
  return Vec3(rotated.x() + mount.x, rotated.y() + mount.y, p_arm.z() + mount.plate_height);
}

}  // namespace fidseek::kinematics
