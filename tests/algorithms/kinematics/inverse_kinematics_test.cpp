// Tool-down inverse kinematics: round trips over random reachable targets, refusals of targets
// no configuration can reach, and no heap on the solve path.
//
// Random reachable targets are built without the solver: draw shoulder_roll .. elbow_pitch
// (q1..q4) and wrist_roll (q7) uniformly within their limits, then choose elbow_yaw (q5) and
// wrist_pitch (q6) in closed form so the tool points down. With R4 = Rz(q1) Rx(q2) R(-y)(q3)
// Rx(q4) and the tool axis R4 R(-y)(q5) Rx(q6) z = -z, let u = R4^T (0, 0, -1). Since
//   R(-y)(q5) Rx(q6) z = (-sin q5 cos q6, -sin q6, cos q5 cos q6),
// q6 = asin(-u_y) (the root with cos q6 > 0) and q5 = atan2(-u_x, u_z). Draws whose q5 or q6
// fall outside the limits are discarded. The target is the FK tool position of that vector.

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "algorithms/common/random.hpp"
#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/forward_kinematics.hpp"
#include "algorithms/kinematics/inverse_kinematics.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::Mat3;
using fidseek::Vec3;
using fidseek::Xoshiro256StarStar;
using fidseek::test::count_allocations;
using namespace fidseek::kinematics;

namespace {

constexpr double kPositionBound = 0.1e-3;  // m, the round-trip requirement
constexpr double kAxisBound = 1e-4;        // rad, tool axis from straight down
constexpr double kSeedNoise = 0.2;         // rad, warm start = true joints +- this, per joint

Mat3 rotation_about(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

double uniform(Xoshiro256StarStar& rng, double low, double high) {
  return low + (high - low) * rng.uniform01();
}

// A random joint vector with the tool pointing straight down (closed form above).
JointVector random_tool_down_joints(const ArmConfig& arm, Xoshiro256StarStar& rng) {
  for (;;) {
    JointVector q;
    for (int i = 0; i < kJointCount; ++i) {
      q(i) = uniform(rng, arm.lower_limit(i), arm.upper_limit(i));
    }
    const Mat3 r4 = rotation_about(Vec3::UnitZ(), q(0)) * rotation_about(Vec3::UnitX(), q(1)) *
                    rotation_about(-Vec3::UnitY(), q(2)) * rotation_about(Vec3::UnitX(), q(3));
    const Vec3 u = r4.transpose() * Vec3(0.0, 0.0, -1.0);
    q(kElbowYaw) = std::atan2(-u.x(), u.z());
    q(kWristPitch) = std::asin(-u.y());
    if (q(kElbowYaw) >= arm.lower_limit(kElbowYaw) && q(kElbowYaw) <= arm.upper_limit(kElbowYaw) &&
        q(kWristPitch) >= arm.lower_limit(kWristPitch) &&
        q(kWristPitch) <= arm.upper_limit(kWristPitch)) {
      return q;
    }
  }
}

bool within_limits(const ArmConfig& arm, const JointVector& q) {
  return (q.array() >= arm.lower_limit.array()).all() &&
         (q.array() <= arm.upper_limit.array()).all();
}

}  // namespace

SCENARIO("random reachable targets round-trip through IK and FK") {
  const ArmConfig arm;
  const ToolDownIk ik(arm);
  Xoshiro256StarStar rng(20180601);
  constexpr int kTargets = 10000;

  int generator_not_down = 0;
  int failed = 0;
  int position_off = 0;
  int axis_off = 0;
  int outside_limits = 0;
  double worst_position = 0.0;
  double worst_axis = 0.0;
  for (int n = 0; n < kTargets; ++n) {
    const JointVector truth = random_tool_down_joints(arm, rng);
    const ToolPose goal = tool_pose_in_arm(arm, truth);
    if (tool_axis_angle_from_down(goal) > 1e-9) {
      ++generator_not_down;
    }
    JointVector seed = truth;
    for (int i = 0; i < kJointCount; ++i) {
      seed(i) += uniform(rng, -kSeedNoise, kSeedNoise);
    }
    const IkResult result = ik.solve(goal.position, seed);
    if (!result.ok()) {
      ++failed;
      continue;
    }
    const ToolPose reached = tool_pose_in_arm(arm, result.joints);
    const double position = (reached.position - goal.position).norm();
    const double axis = tool_axis_angle_from_down(reached);
    worst_position = std::max(worst_position, position);
    worst_axis = std::max(worst_axis, axis);
    position_off += position > kPositionBound ? 1 : 0;
    axis_off += axis > kAxisBound ? 1 : 0;
    outside_limits += within_limits(arm, result.joints) ? 0 : 1;
  }
  INFO("worst position error " << worst_position << " m, worst axis error " << worst_axis
                               << " rad");
  THEN("every target is reached within 0.1 mm, tool within 1e-4 rad of down, inside limits") {
    CHECK(generator_not_down == 0);
    CHECK(failed == 0);
    CHECK(position_off == 0);
    CHECK(axis_off == 0);
    CHECK(outside_limits == 0);
  }
}

SCENARIO("targets no tool-down configuration reaches are refused") {
  const ArmConfig arm;
  const ToolDownIk ik(arm);
  const JointVector seed = ik.ready_seed(Vec3(0.0, 0.25, -0.14));
  GIVEN("a target 1 m to the side at the search height") {
    const IkResult result = ik.solve(Vec3(0.0, 1.0, -0.14), seed);
    THEN("it is out of reach and the seed comes back, not a solution") {
      CHECK(result.status == IkStatus::kOutOfReach);
      CHECK_FALSE(result.ok());
      CHECK(result.joints == seed);
    }
  }
  GIVEN("a target 0.6 m above the base plate") {
    // Tool down at z = 0.6 puts the wrist 0.6 + 0.13085 m up, 0.553 m above the shoulder pitch
    // joint (0.1775 m): more than the 0.427 m of links between them plus 0.055 m of offsets.
    const IkResult result = ik.solve(Vec3(0.0, 0.1, 0.6), seed);
    THEN("it is out of reach") { CHECK(result.status == IkStatus::kOutOfReach); }
  }
  GIVEN("a target 0.45 m above the base plate, under the geometric bound but too high") {
    // Pointing down, the tool cannot rise far above the shoulder: the pitch joints' 105 deg
    // limits leave no way to fold the last links back down from high up. Tool-down
    // configurations drawn over the whole joint space (the generator above, 2e6 draws) never
    // put the tool higher than 0.29 m above the plate.
    const IkResult result = ik.solve(Vec3(0.0, 0.05, 0.45), seed);
    THEN("IK fails and says so") {
      CHECK_FALSE(result.ok());
      CHECK(result.status != IkStatus::kOutOfReach);
      CHECK(result.joints == seed);
    }
  }
  GIVEN("a target that is not a number") {
    const IkResult result = ik.solve(Vec3(std::nan(""), 0.2, -0.1), seed);
    THEN("it is refused") { CHECK(result.status == IkStatus::kOutOfReach); }
  }
}

SCENARIO("a reachable target at the search height from the ready seed") {
  const ArmConfig arm;
  const ToolDownIk ik(arm);
  // A fiducial 0.25 m to the +y side of the mount, tool 0.10 m above the ground: in A the
  // target is 0.24 m below the base plate height minus 0.10 m, i.e. z = -0.14.
  const Vec3 target(0.05, 0.25, -0.14);
  const IkResult result = ik.solve(target, ik.ready_seed(target));
  THEN("it converges within the tolerance, well inside the iteration budget") {
    REQUIRE(result.ok());
    const ToolPose reached = tool_pose_in_arm(arm, result.joints);
    CHECK((reached.position - target).norm() <= 0.05e-3);
    CHECK(tool_axis_angle_from_down(reached) <= 1e-4);
    CHECK(result.iterations < ik.options().max_iterations);
    CHECK(within_limits(arm, result.joints));
  }
  THEN("the same target in the base frame gives the same answer") {
    const Vec3 in_base = arm_to_base(arm.mount, target);
    const IkResult again = ik.solve_in_base(in_base, ik.ready_seed(target));
    REQUIRE(again.ok());
    CHECK((again.joints - result.joints).norm() < 1e-12);
  }
}

SCENARIO("the IK solve path does not allocate") {
  const ArmConfig arm;
  const ToolDownIk ik(arm);
  const Vec3 near_target(0.0, 0.25, -0.14);
  const Vec3 far_target(0.0, 1.0, -0.14);
  const Vec3 high_target(0.0, 0.05, 0.45);
  const JointVector seed = ik.ready_seed(near_target);
  IkResult converged;
  IkResult out_of_reach;
  IkResult failed;
  const std::size_t allocations = count_allocations([&] {
    converged = ik.solve(near_target, seed);
    out_of_reach = ik.solve(far_target, seed);
    failed = ik.solve(high_target, seed);
  });
  CHECK(converged.ok());
  CHECK(out_of_reach.status == IkStatus::kOutOfReach);
  CHECK_FALSE(failed.ok());
  CHECK(allocations == 0);
}

SCENARIO("nonsense IK options are refused at construction") {
  const ArmConfig arm;
  IkOptions options;
  options.max_iterations = 0;
  CHECK_THROWS_AS(ToolDownIk(arm, options), std::invalid_argument);
  options = IkOptions{};
  options.position_tolerance = -1.0;
  CHECK_THROWS_AS(ToolDownIk(arm, options), std::invalid_argument);
  ArmConfig broken;
  broken.max_accel(kShoulderRoll) = -1.0;
  CHECK_THROWS_AS(ToolDownIk(broken), std::invalid_argument);
}
