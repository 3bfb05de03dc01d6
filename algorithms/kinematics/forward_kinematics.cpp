#include "algorithms/kinematics/forward_kinematics.hpp"

#include <cmath>

namespace fidseek::kinematics {

Mat3 axis_rotation(const Vec3& k, double angle) {
  // R = I cos(t) + sin(t) [k]x + (1 - cos(t)) k k^T
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double v = 1.0 - c;
  Mat3 r;
  r << c + k.x() * k.x() * v, k.x() * k.y() * v - k.z() * s, k.x() * k.z() * v + k.y() * s,
      k.y() * k.x() * v + k.z() * s, c + k.y() * k.y() * v, k.y() * k.z() * v - k.x() * s,
      k.z() * k.x() * v - k.y() * s, k.z() * k.y() * v + k.x() * s, c + k.z() * k.z() * v;
  return r;
}

ChainState compute_chain(const ArmConfig& config, const JointVector& q) {
  ChainState chain;
  Mat3 rotation = Mat3::Identity();
  Vec3 position = Vec3::Zero();
  for (int i = 0; i < kJointCount; ++i) {
    const JointGeometry& joint = config.joints[static_cast<std::size_t>(i)];
    position += rotation * joint.origin;
    chain.joint_origin[static_cast<std::size_t>(i)] = position;
    chain.joint_axis[static_cast<std::size_t>(i)] = rotation * joint.axis;
    rotation = rotation * axis_rotation(joint.axis, q(i));
  }
  chain.tool.position = position + rotation * config.tool_offset;
  chain.tool.rotation = rotation;
  return chain;
}

ToolPose tool_pose_in_arm(const ArmConfig& config, const JointVector& q) {
  return compute_chain(config, q).tool;
}

Vec2 beam_ground_point(const ToolPose& tool) {
  const Vec3 axis = tool.rotation.col(2);
  if (axis.z() < -0.5) {
    const double reach_ground = -tool.position.z() / axis.z();
    const Vec3 ground = tool.position + reach_ground * axis;
    return Vec2(ground.x(), ground.y());
  }
  return Vec2(tool.position.x(), tool.position.y());
}

ToolPose tool_pose_in_base(const ArmConfig& config, const JointVector& q) {
  const ToolPose in_arm = tool_pose_in_arm(config, q);
  ToolPose in_base;
  in_base.position = arm_to_base(config.mount, in_arm.position);
  in_base.rotation = axis_rotation(Vec3::UnitZ(), config.mount.yaw) * in_arm.rotation;
  return in_base;
}

double tool_axis_angle_from_down(const ToolPose& tool) {
  const Vec3 axis = tool.rotation.col(2);
  const double horizontal = std::hypot(axis.x(), axis.y());
  return std::atan2(horizontal, -axis.z());
}

}  // namespace fidseek::kinematics
