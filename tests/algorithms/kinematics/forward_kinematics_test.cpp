// Forward kinematics against poses computed by hand from the URDF table in
// reference/cyton-dynamixel.md (origins in metres, rpy = 0):
//
//   joint           origin xyz                      axis
//   shoulder_roll   0, 0, 0.05315                   +z
//   shoulder_pitch  0.0205, 0, 0.12435              +x
//   shoulder_yaw    -0.0215, -0.0205, 0.1255        -y
//   elbow_pitch     0.018, 0.0206, 0.1158           +x
//   elbow_yaw       -0.0171, -0.018, 0.09746        -y
//   wrist_pitch     0.02626, 0.018, 0.0718          +x
//   wrist_roll      -0.026255, 0, 0.051425          +z
//   tool (fixed)    -0.002316, 0.0079, 0.079425
//
// At q = 0 every frame is parallel to A, so the tool is at the sum of the offsets:
//   x = 0.0205 - 0.0215 + 0.018 - 0.0171 + 0.02626 - 0.026255 - 0.002316 = -0.002411
//   y = -0.0205 + 0.0206 - 0.018 + 0.018 + 0.0079                        =  0.008
//   z = 0.05315 + 0.12435 + 0.1255 + 0.1158 + 0.09746 + 0.0718 + 0.051425 + 0.079425 = 0.71891

#include <catch2/catch.hpp>
#include <cmath>

#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/forward_kinematics.hpp"

using fidseek::Mat3;
using fidseek::Vec3;
using namespace fidseek::kinematics;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kExact = 1e-12;

const Vec3 kToolAtZero(-0.002411, 0.008, 0.71891);

bool near(const Vec3& a, const Vec3& b, double tolerance) { return (a - b).norm() <= tolerance; }
bool near(const Mat3& a, const Mat3& b, double tolerance) {
  return (a - b).cwiseAbs().maxCoeff() <= tolerance;
}

JointVector joints_with(int index, double angle) {
  JointVector q = JointVector::Zero();
  q(index) = angle;
  return q;
}

}  // namespace

SCENARIO("the arm at q = 0 stands straight up") {
  const ArmConfig arm;
  const ChainState chain = compute_chain(arm, JointVector::Zero());
  THEN("the tool is at the sum of the URDF offsets, 0.719 m above the base plate") {
    CHECK(near(chain.tool.position, kToolAtZero, kExact));
    CHECK(near(chain.tool.rotation, Mat3::Identity(), kExact));
  }
  THEN("the shoulder pitch axis is 0.1775 m up and 0.541 m below the tool") {
    CHECK(near(chain.joint_origin[kShoulderPitch], Vec3(0.0205, 0.0, 0.1775), kExact));
    CHECK(chain.tool.position.z() - chain.joint_origin[kShoulderPitch].z() ==
          Approx(0.54141).margin(kExact));
  }
  THEN("the joint axes are the table's axes") {
    CHECK(near(chain.joint_axis[kShoulderRoll], Vec3(0, 0, 1), kExact));
    CHECK(near(chain.joint_axis[kShoulderYaw], Vec3(0, -1, 0), kExact));
    CHECK(near(chain.joint_axis[kWristPitch], Vec3(1, 0, 0), kExact));
  }
  THEN("the tool axis points straight up, pi away from down") {
    CHECK(tool_axis_angle_from_down(chain.tool) == Approx(kPi).margin(kExact));
  }
}

SCENARIO("single-joint rotations move the chain above the joint rigidly") {
  const ArmConfig arm;
  GIVEN("shoulder_roll at +90 deg") {
    // The roll axis is A's z through A's origin: the whole arm turns, (x, y, z) -> (-y, x, z).
    const ToolPose tool = tool_pose_in_arm(arm, joints_with(kShoulderRoll, kPi / 2));
    THEN("the tool is the q = 0 tool turned a quarter about z") {
      CHECK(near(tool.position, Vec3(-0.008, -0.002411, 0.71891), kExact));
      Mat3 rz90;
      rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
      CHECK(near(tool.rotation, rz90, kExact));
    }
  }
  GIVEN("shoulder_pitch at +90 deg") {
    // Pivot p2 = (0.0205, 0, 0.1775); tool - p2 = (-0.022911, 0.008, 0.54141);
    // Rx(90) (x, y, z) = (x, -z, y) = (-0.022911, -0.54141, 0.008); tool = p2 + that.
    const ToolPose tool = tool_pose_in_arm(arm, joints_with(kShoulderPitch, kPi / 2));
    THEN("the arm lies along -y at the shoulder's height") {
      CHECK(near(tool.position, Vec3(-0.002411, -0.54141, 0.1855), kExact));
      CHECK(near(Vec3(tool.rotation.col(2)), Vec3(0, -1, 0), kExact));
    }
  }
  GIVEN("shoulder_yaw at +90 deg") {
    // Pivot p3 = (-0.001, -0.0205, 0.303); tool - p3 = (-0.001411, 0.0285, 0.41591);
    // a turn of +90 deg about -y maps (x, y, z) -> (-z, y, x) = (-0.41591, 0.0285, -0.001411).
    const ToolPose tool = tool_pose_in_arm(arm, joints_with(kShoulderYaw, kPi / 2));
    THEN("the arm above the shoulder yaw lies along -x") {
      CHECK(near(tool.position, Vec3(-0.41691, 0.008, 0.301589), kExact));
      CHECK(near(Vec3(tool.rotation.col(2)), Vec3(-1, 0, 0), kExact));
    }
  }
  GIVEN("wrist_roll at any angle") {
    // Only the tool offset turns: its (x, y) = (-0.002316, 0.0079) about the roll axis, which is
    // at (x, y) = (-0.002411 + 0.002316, 0.008 - 0.0079) = (-0.000095, 0.0001).
    const double angle = 0.7;
    const ToolPose tool = tool_pose_in_arm(arm, joints_with(kWristRoll, angle));
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const Vec3 expected(-0.000095 + c * -0.002316 - s * 0.0079, 0.0001 + s * -0.002316 + c * 0.0079,
                        0.71891);
    THEN("the tool circles the roll axis at the same height") {
      CHECK(near(tool.position, expected, kExact));
    }
  }
}

SCENARIO("shoulder and elbow pitched -90 deg each point the tool straight down") {
  // Rx(-90) (x, y, z) = (x, z, -y).  p2 = (0.0205, 0, 0.1775);
  // p3 = p2 + Rx(-90) (-0.0215, -0.0205, 0.1255) = (-0.001, 0.1255, 0.198);
  // p4 = p3 + Rx(-90) (0.018, 0.0206, 0.1158) = (0.017, 0.2413, 0.1774).
  // Above p4 the chain is turned by Rx(-180): (x, y, z) -> (x, -y, -z). At q = 0, p4 is at
  // (0.017, 0.0001, 0.4188), so tool - p4 = (-0.019411, 0.0079, 0.30011) becomes
  // (-0.019411, -0.0079, -0.30011): tool = (-0.002411, 0.2334, -0.12271).
  const ArmConfig arm;
  JointVector q = JointVector::Zero();
  q(kShoulderPitch) = -kPi / 2;
  q(kElbowPitch) = -kPi / 2;
  const ChainState chain = compute_chain(arm, q);
  THEN("the elbow and the tool are where the hand computation puts them") {
    CHECK(near(chain.joint_origin[kElbowPitch], Vec3(0.017, 0.2413, 0.1774), kExact));
    CHECK(near(chain.tool.position, Vec3(-0.002411, 0.2334, -0.12271), kExact));
    CHECK(near(chain.tool.rotation, Vec3(1, -1, -1).asDiagonal().toDenseMatrix(), kExact));
    CHECK(tool_axis_angle_from_down(chain.tool) == Approx(0.0).margin(kExact));
  }
}

SCENARIO("the mount places the arm frame in the base frame") {
  ArmConfig arm;
  arm.mount = MountPose{0.1, 0.2, kPi / 2, 0.3};
  GIVEN("the arm at q = 0 on a mount turned a quarter to the left") {
    const ToolPose tool = tool_pose_in_base(arm, JointVector::Zero());
    THEN("the tool is the mount plus the q = 0 tool turned by the yaw") {
      // Rz(90) (-0.002411, 0.008) = (-0.008, -0.002411)
      CHECK(near(tool.position, Vec3(0.1 - 0.008, 0.2 - 0.002411, 0.3 + 0.71891), kExact));
      CHECK(near(Vec3(tool.rotation.col(0)), Vec3(0, 1, 0), kExact));
    }
  }
  GIVEN("a point of B") {
    const Vec3 p_base(0.5, -0.3, 0.1);
    const Vec3 p_arm = base_to_arm(arm.mount, p_base);
    THEN("it is seen from the mount with the yaw undone, and maps back") {
      // p - mount = (0.4, -0.5, -0.2); Rz(-90) (x, y) = (y, -x) = (-0.5, -0.4)
      CHECK(near(p_arm, Vec3(-0.5, -0.4, -0.2), kExact));
      CHECK(near(arm_to_base(arm.mount, p_arm), p_base, kExact));
    }
  }
}

SCENARIO("the default configuration is accepted and nonsense is refused") {
  ArmConfig arm;
  CHECK(check_arm_config(arm) == nullptr);
  arm.max_speed(kElbowPitch) = 0.0;
  CHECK(check_arm_config(arm) != nullptr);
  arm = ArmConfig{};
  arm.lower_limit(kWristRoll) = arm.upper_limit(kWristRoll);
  CHECK(check_arm_config(arm) != nullptr);
  arm = ArmConfig{};
  arm.joints[kElbowYaw].axis = Vec3(0.0, -2.0, 0.0);
  CHECK(check_arm_config(arm) != nullptr);
}
