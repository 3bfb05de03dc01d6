#pragma once
// The Cyton 1500's joint space: seven revolute joints, radians, in chain order
// (shoulder_roll, shoulder_pitch, shoulder_yaw, elbow_pitch, elbow_yaw, wrist_pitch, wrist_roll).

#include <Eigen/Core>

namespace fidseek::kinematics {

inline constexpr int kJointCount = 7;

using JointVector = Eigen::Matrix<double, kJointCount, 1>;

// Named indices into a JointVector (servo ids 0..6 on the Dynamixel bus, same order).
enum JointIndex : int {
  kShoulderRoll = 0,
  kShoulderPitch = 1,
  kShoulderYaw = 2,
  kElbowPitch = 3,
  kElbowYaw = 4,
  kWristPitch = 5,
  kWristRoll = 6,
};

}  // namespace fidseek::kinematics
