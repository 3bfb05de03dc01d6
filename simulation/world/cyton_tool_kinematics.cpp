#include "simulation/world/cyton_tool_kinematics.hpp"

#include "algorithms/kinematics/forward_kinematics.hpp"

namespace fidseek::sim {

CytonToolKinematics::CytonToolKinematics(const kinematics::ArmConfig& config)
    : config_(config), lever_bound_(config.tool_offset.norm()) {
  for (const kinematics::JointGeometry& joint : config.joints) {
    lever_bound_ += joint.origin.norm();
  }
}

ToolRay CytonToolKinematics::tool_in_base(const JointVector& q) const {
  const kinematics::ToolPose pose = kinematics::tool_pose_in_base(config_, q);
  ToolRay ray;
  ray.position = pose.position;
  ray.axis = pose.rotation.col(2);
  return ray;
}

kinematics::ArmConfig arm_config(const Scenario& scenario) {
  kinematics::ArmConfig config;
  config.mount.x = scenario.arm.mount.x();
  config.mount.y = scenario.arm.mount.y();
  config.mount.plate_height = scenario.arm.mount.z();
  config.mount.yaw = scenario.arm.mount_yaw;
  config.max_speed = kinematics::JointVector::Constant(scenario.arm.joint_speed);
  config.max_accel = kinematics::JointVector::Constant(scenario.arm.joint_acceleration);
  return config;
}

}  // namespace fidseek::sim
