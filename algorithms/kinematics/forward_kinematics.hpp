#pragma once
// Forward kinematics of the Cyton 1500 chain (URDF convention, rpy = 0 for every joint):
//
//   T_A,i = T_A,i-1 * Trans(origin_i) * Rot(axis_i, q_i),   T_A,0 = I,
//   tool  = T_A,7 * Trans(tool_offset).
//
// Everything is in the arm frame A unless the name says base (B); see arm_config.hpp.
// No allocation; fixed-size Eigen types only.

#include <array>

#include "algorithms/common/geometry.hpp"
#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/joint_vector.hpp"

namespace fidseek::kinematics {

struct ToolPose {
  Vec3 position = Vec3::Zero();      // tool frame origin
  Mat3 rotation = Mat3::Identity();  // tool frame axes as columns; column 2 is the tool axis
};

// The whole chain at one configuration: what the Jacobian needs.
struct ChainState {
  std::array<Vec3, kJointCount> joint_origin;  // joint i's origin (a point on its axis), in A
  std::array<Vec3, kJointCount> joint_axis;    // joint i's unit axis, in A
  ToolPose tool;                               // in A
};

// Rotation by angle about a unit axis (Rodrigues).
[[nodiscard]] Mat3 axis_rotation(const Vec3& unit_axis, double angle);

[[nodiscard]] ChainState compute_chain(const ArmConfig& config, const JointVector& q);

[[nodiscard]] ToolPose tool_pose_in_arm(const ArmConfig& config, const JointVector& q);

// The tool pose in the base frame B (through the configured mount).
[[nodiscard]] ToolPose tool_pose_in_base(const ArmConfig& config, const JointVector& q);

// Where a beam along the tool axis meets the ground plane z = 0 of the pose's frame (B for
// tool_pose_in_base); the tool point's own ground projection if the axis is not pointing down
// (more than 60 deg from straight down).
[[nodiscard]] Vec2 beam_ground_point(const ToolPose& tool);

// Angle between the tool axis and straight down (-z), in [0, pi]. Mount yaw does not change
// it, so it is the same in A and B.
[[nodiscard]] double tool_axis_angle_from_down(const ToolPose& tool);

}  // namespace fidseek::kinematics
