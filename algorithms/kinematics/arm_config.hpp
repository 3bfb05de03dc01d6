#pragma once
// Configuration of the Cyton 1500 arm on the Pioneer 3-DX: chain geometry, mount pose, joint
// limits, joint speeds and accelerations. A plain struct; every default is documented here and
// meant to be re-measured on the real robot and overridden by configuration.
//
// Frames (right-handed, z up, metres):
//   B  base frame on the ground under the base centre, x forward.
//   A  arm frame at the mount: origin on the arm's base plate (where the URDF chain starts),
//      z up, rotated by `mount.yaw` about B's z.  p_B = (mount.x, mount.y, mount.plate_height)
//      + Rz(mount.yaw) p_A.
//
// Mount defaults, and why (reasoning for the paper's layout, table 1):
//   - plate_height 0.24 m: the arm's base plate sits directly on the Pioneer 3-DX top plate,
//     which is about 0.24 m above the ground.
//   - yaw 0: A is aligned with B. The shoulder roll (+-150 deg) then has its blind sector
//     (bearings -120 deg .. -60 deg about the mount axis) on the -y side, away from the
//     fiducials, and its mid-range (roll 0 with the pitch joints bent negative) reaches toward
//     +y, where the fiducials are.
//   - x 0: over the base centre, so fiducials enter and leave reach symmetrically about the
//     base's x position.
//   - y +0.10 m: offset toward the fiducial side on the deck (the Pioneer 3-DX deck is about
//     0.38 m wide, so 0.10 m keeps the arm's ~0.1 m base plate on the deck). The fiducials
//     (y = 0.32 .. 0.37 m) are then 0.22 .. 0.27 m to the side of the mount axis. With the tool
//     pointing down 0.10 m above the ground (the search height), compute_reach() (reach.hpp)
//     gives an outer radius r of about 0.356 m and an inner limit of about 0.103 m about the
//     mount axis, the same in every direction of the sector that matters. The fiducial band,
//     widened by the 4 cm search radius (0.18 .. 0.31 m to the side), sits in the middle of that
//     annulus, and each fiducial stays in reach for +-0.23 .. 0.28 m of base travel (15 s at
//     3 cm/s, 46 s at 1 cm/s).

#include <array>

#include "algorithms/common/geometry.hpp"
#include "algorithms/kinematics/joint_vector.hpp"

namespace fidseek::kinematics {

// One revolute joint of the chain: its origin in the parent joint's frame (metres, rpy = 0) and
// its unit rotation axis in its own frame.
struct JointGeometry {
  Vec3 origin = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
};

// The Cyton Gamma/Epsilon 1500 URDF (reference/cyton-dynamixel.md, "Kinematics" table).
// wrist_pitch: the table's axis is +x; one public copy says -x. +x is used here; a reversed
// servo is a sign at the codec boundary, not a change of the model.
inline std::array<JointGeometry, kJointCount> cyton_1500_joints() {
  return {{
      {Vec3(0.0, 0.0, 0.05315), Vec3(0.0, 0.0, 1.0)},          // shoulder_roll
      {Vec3(0.0205, 0.0, 0.12435), Vec3(1.0, 0.0, 0.0)},       // shoulder_pitch
      {Vec3(-0.0215, -0.0205, 0.1255), Vec3(0.0, -1.0, 0.0)},  // shoulder_yaw
      {Vec3(0.018, 0.0206, 0.1158), Vec3(1.0, 0.0, 0.0)},      // elbow_pitch
      {Vec3(-0.0171, -0.018, 0.09746), Vec3(0.0, -1.0, 0.0)},  // elbow_yaw
      {Vec3(0.02626, 0.018, 0.0718), Vec3(1.0, 0.0, 0.0)},     // wrist_pitch
      {Vec3(-0.026255, 0.0, 0.051425), Vec3(0.0, 0.0, 1.0)},   // wrist_roll
  }};
}

// The fixed tool frame in the wrist_roll frame (same table, "tool (fixed)"). The tool axis is
// the tool frame's z; "tool pointing down" means that axis is -z of B.
inline Vec3 cyton_1500_tool_offset() { return Vec3(-0.002316, 0.0079, 0.079425); }

// URDF limits: +-2.618 rad (150 deg) for the two rolls, +-1.8326 rad (105 deg) for the rest.
inline JointVector cyton_1500_lower_limits() {
  JointVector q;
  q << -2.618, -1.8326, -1.8326, -1.8326, -1.8326, -1.8326, -2.618;
  return q;
}
inline JointVector cyton_1500_upper_limits() { return -cyton_1500_lower_limits(); }

// The tool's height above the ground while searching, m: 33 mm above the collimator tops
// (66.7 mm, paper sec. 3), room for the tool and the start-pose error without touching a tube.
// The default of both PlannerConfig::search_height and ReachOptions::tool_height.
inline constexpr double kDefaultSearchHeight = 0.10;

// Where the arm stands on the base (see the reasoning at the top of this file).
struct MountPose {
  double x = 0.0;              // m, along B's x
  double y = 0.10;             // m, along B's y (toward the fiducials)
  double yaw = 0.0;            // rad, A's x relative to B's x, counter-clockwise
  double plate_height = 0.24;  // m, the arm's base plate above the ground (B's z of A's origin)
};

struct ArmConfig {
  std::array<JointGeometry, kJointCount> joints = cyton_1500_joints();
  Vec3 tool_offset = cyton_1500_tool_offset();
  MountPose mount;
  JointVector lower_limit = cyton_1500_lower_limits();  // rad
  JointVector upper_limit = cyton_1500_upper_limits();  // rad
  // 1.0 rad/s per joint: the speed the public MoveIt configurations use (well below the MX
  // servos' no-load 5.8 .. 6.6 rad/s, so it holds under load).
  JointVector max_speed = JointVector::Constant(1.0);  // rad/s
  // 4 rad/s^2 per joint: no public source gives one. The MX goal-acceleration register reaches
  // about 38 rad/s^2, far more than the shoulder servos can give the outstretched arm; 4 rad/s^2
  // reaches the 1 rad/s cruise in 0.25 s over 0.125 rad, a gentle ramp that keeps the link
  // vibration of a ~0.5 m arm on a moving base small. Re-measure on the robot.
  JointVector max_accel = JointVector::Constant(4.0);  // rad/s^2
};

// nullptr when the configuration can be used, otherwise what is wrong with it (for the
// configuration edge, which reports it and refuses to start).
[[nodiscard]] const char* check_arm_config(const ArmConfig& config);

// Point transforms between the base frame B and the arm frame A (see the frame note above).
[[nodiscard]] Vec3 base_to_arm(const MountPose& mount, const Vec3& p_base);
[[nodiscard]] Vec3 arm_to_base(const MountPose& mount, const Vec3& p_arm);
// A direction (not a point) from B to A: turned by -yaw about z, no offset.
[[nodiscard]] Vec3 base_to_arm_direction(const MountPose& mount, const Vec3& d_base);

// The ground-plane point of B under the arm's mount: the vertical axis the reach radius is
// measured about.
[[nodiscard]] inline Vec2 mount_axis_in_base(const MountPose& mount) {
  return Vec2(mount.x, mount.y);
}

}  // namespace fidseek::kinematics
