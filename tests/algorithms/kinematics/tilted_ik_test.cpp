// IK with a commanded tool axis (the 6DOF search, issue 12): round trips over random reachable
// targets whose tool axis leans up to 0.2 (11.3 deg) per axis from straight down, the tool-down
// path unchanged, refusals, and no heap on the solve path.
//
// Targets are built without the solver, as inverse_kinematics_test.cpp does for tool down:
// draw q1..q4 and q7 uniformly within their limits, then choose q5 and q6 in closed form so the
// tool axis is the wanted d. With R4 = Rz(q1) Rx(q2) R(-y)(q3) Rx(q4) and the tool axis
// R4 R(-y)(q5) Rx(q6) z = d, let u = R4^T d. Since
//   R(-y)(q5) Rx(q6) z = (-sin q5 cos q6, -sin q6, cos q5 cos q6),
// q6 = asin(-u_y) (the root with cos q6 > 0) and q5 = atan2(-u_x, u_z). Draws whose q5 or q6
// fall outside the limits are discarded.

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "algorithms/common/random.hpp"
#include "algorithms/common/tool_aim.hpp"
#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/forward_kinematics.hpp"
#include "algorithms/kinematics/inverse_kinematics.hpp"
#include "algorithms/kinematics/kinematic_motion_planner.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::Mat3;
using fidseek::ToolAim;
using fidseek::Vec2;
using fidseek::Vec3;
using fidseek::Xoshiro256StarStar;
using fidseek::test::count_allocations;
using namespace fidseek::kinematics;

namespace {

constexpr double kPositionBound = 0.1e-3;  // m, the round-trip requirement
constexpr double kAxisBound = 1e-4;        // rad, tool axis from the target axis
constexpr double kSeedNoise = 0.2;         // rad per joint
constexpr double kMaxLean = 0.2;           // tan per axis

Mat3 rotation_about(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

double uniform(Xoshiro256StarStar& rng, double low, double high) {
  return low + (high - low) * rng.uniform01();
}

JointVector random_joints_along(const ArmConfig& arm, const Vec3& d, Xoshiro256StarStar& rng) {
  for (;;) {
    JointVector q;
    for (int i = 0; i < kJointCount; ++i) {
      q(i) = uniform(rng, arm.lower_limit(i), arm.upper_limit(i));
    }
    const Mat3 r4 = rotation_about(Vec3::UnitZ(), q(0)) * rotation_about(Vec3::UnitX(), q(1)) *
                    rotation_about(-Vec3::UnitY(), q(2)) * rotation_about(Vec3::UnitX(), q(3));
    const Vec3 u = r4.transpose() * d;
    q(kElbowYaw) = std::atan2(-u.x(), u.z());
    q(kWristPitch) = std::asin(-u.y());
    if (q(kElbowYaw) >= arm.lower_limit(kElbowYaw) && q(kElbowYaw) <= arm.upper_limit(kElbowYaw) &&
        q(kWristPitch) >= arm.lower_limit(kWristPitch) &&
        q(kWristPitch) <= arm.upper_limit(kWristPitch)) {
      return q;
    }
  }
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

SCENARIO("random reachable targets with a leaning tool round-trip through IK and FK") {
  const ArmConfig arm;
  const ToolDownIk ik(arm);
  Xoshiro256StarStar rng(20261215);
  constexpr int kTargets = 10000;

  int failed = 0;
  int position_off = 0;
  int axis_off = 0;
  double worst_position = 0.0;
  double worst_axis = 0.0;
  double worst_generated = 0.0;
  for (int n = 0; n < kTargets; ++n) {
    const Vec2 lean(uniform(rng, -kMaxLean, kMaxLean), uniform(rng, -kMaxLean, kMaxLean));
    const Vec3 d = fidseek::beam_axis(lean);
    const JointVector truth = random_joints_along(arm, d, rng);
    const ToolPose goal = tool_pose_in_arm(arm, truth);
    worst_generated = std::max(worst_generated, angle_between(goal.rotation.col(2), d));
    JointVector seed = truth;
    for (int i = 0; i < kJointCount; ++i) {
      seed(i) += uniform(rng, -kSeedNoise, kSeedNoise);
    }
    const IkResult result = ik.solve(goal.position, d, seed);
    if (!result.ok()) {
      ++failed;
      continue;
    }
    const ToolPose reached = tool_pose_in_arm(arm, result.joints);
    const double position = (reached.position - goal.position).norm();
    const double axis = angle_between(reached.rotation.col(2), d);
    worst_position = std::max(worst_position, position);
    worst_axis = std::max(worst_axis, axis);
    position_off += position > kPositionBound ? 1 : 0;
    axis_off += axis > kAxisBound ? 1 : 0;
  }
  std::printf(
      "tilted IK round trips: %d targets, %d failed, worst position %.3g m, worst axis "
      "%.3g rad\n",
      kTargets, failed, worst_position, worst_axis);
  THEN("every target is reached within 0.1 mm, the tool within 1e-4 rad of its axis") {
    CHECK(worst_generated < 1e-9);
    CHECK(failed == 0);
    CHECK(position_off == 0);
    CHECK(axis_off == 0);
  }
}

SCENARIO("the tool-down axis gives the tool-down solution bit for bit") {
  const ArmConfig arm;
  const ToolDownIk ik(arm);
  const Vec3 target(0.0, 0.25, -0.14);
  const JointVector seed = ik.ready_seed(target);
  const IkResult down = ik.solve(target, seed);
  const IkResult along = ik.solve(target, Vec3(0.0, 0.0, -2.0), seed);
  REQUIRE(down.ok());
  CHECK(along.joints == down.joints);
  CHECK(along.iterations == down.iterations);
}

SCENARIO("a leaning tool is refused where no configuration reaches and when the axis is void") {
  const ArmConfig arm;
  const ToolDownIk ik(arm);
  const Vec3 near(0.0, 0.25, -0.14);
  const JointVector seed = ik.ready_seed(near);
  CHECK(ik.solve(Vec3(0.0, 1.0, -0.14), fidseek::beam_axis(Vec2(0.1, 0.0)), seed).status ==
        IkStatus::kOutOfReach);
  CHECK(ik.solve(near, Vec3::Zero(), seed).status == IkStatus::kOutOfReach);
  CHECK(ik.solve(near, Vec3(std::nan(""), 0.0, -1.0), seed).status == IkStatus::kOutOfReach);
}

SCENARIO("the planner stands a leaning tool h lean beside its ground crossing, without heap") {
  const ArmConfig arm;
  PlannerConfig config;
  KinematicMotionPlanner planner(arm, config);
  // A fiducial 0.25 m to the +y side of the mount's axis, the tool leaning 0.1 along +x.
  const ToolAim aim{Vec2(arm.mount.x, arm.mount.y + 0.25), Vec2(0.1, 0.0)};
  const Vec3 tool = planner.tool_target(aim);
  CHECK(tool.x() == Approx(aim.ground.x() + 0.1 * config.search_height));
  CHECK(tool.y() == Approx(aim.ground.y()));
  planner.begin();
  const fidseek::MoveTime first = planner.next(aim);
  REQUIRE(first.reachable);
  const ToolPose reached = tool_pose_in_base(arm, planner.joints());
  const Vec3 axis = reached.rotation.col(2);
  // The beam from the tool reaches the ground at the aim's crossing.
  const Vec3 ground = reached.position + (-reached.position.z() / axis.z()) * axis;
  CHECK((Vec2(ground.x(), ground.y()) - aim.ground).norm() < 1e-4);
  CHECK((fidseek::lean_of(axis) - aim.lean).norm() < 1e-4);
  const ToolAim next{aim.ground + Vec2(0.01, 0.0), Vec2(0.0, 0.1)};
  const auto allocations = count_allocations([&] { (void)planner.next(next); });
  CHECK(allocations == 0);
}
