// The kinematic motion planner behind the retiming's delta_k: tool placement per target, the
// move time against the timing law computed here from the joint changes, warm starting, the
// handling of unreachable targets, and no heap in begin()/next().

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "algorithms/common/motion_time.hpp"
#include "algorithms/kinematics/forward_kinematics.hpp"
#include "algorithms/kinematics/kinematic_motion_planner.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::MoveTime;
using fidseek::Vec2;
using fidseek::Vec3;
using fidseek::test::count_allocations;
using namespace fidseek::kinematics;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The timing law, written out here: per joint T = D/v + v/a if D >= v^2/a else 2 sqrt(D/a),
// the move lasts the longest of them.
double expected_move_time(const JointVector& from, const JointVector& to, double v, double a) {
  double longest = 0.0;
  for (int i = 0; i < kJointCount; ++i) {
    const double d = std::abs(to(i) - from(i));
    const double t = d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
    longest = std::max(longest, t);
  }
  return longest;
}

// The paper's spiral (eq. 1) about a centre, 12 mm per turn, pi/5 apart, out to 4 cm: a
// realistic search sequence in the base frame.
std::vector<Vec2> spiral_around(const Vec2& centre) {
  std::vector<Vec2> points;
  const double pitch = 0.012 / (2.0 * kPi);
  for (double phi = kPi / 5; pitch * phi <= 0.04 + 1e-12; phi += kPi / 5) {
    points.push_back(centre + pitch * phi * Vec2(std::cos(phi), std::sin(phi)));
  }
  return points;
}

}  // namespace

SCENARIO("the planner puts the tool above each target and times the move") {
  const ArmConfig arm;
  const PlannerConfig config;
  KinematicMotionPlanner planner(arm, config);
  GIVEN("the arm at the ready pose and a fiducial 0.24 m to the side of the mount") {
    const JointVector start = planner.joints();
    planner.begin();
    const Vec2 target(0.03, arm.mount.y + 0.24);
    const MoveTime move = planner.next(target);
    THEN("the tool is at the search height above the target, pointing down") {
      REQUIRE(move.reachable);
      const ToolPose tool = tool_pose_in_base(arm, planner.joints());
      CHECK((tool.position - Vec3(target.x(), target.y(), config.search_height)).norm() <= 0.1e-3);
      CHECK(tool_axis_angle_from_down(tool) <= 1e-4);
    }
    THEN("the time is the slowest joint's trapezoid plus the settle time") {
      const double expected =
          expected_move_time(start, planner.joints(), 1.0, 4.0) + config.settle_time;
      CHECK(move.seconds == Approx(expected).margin(1e-12));
      CHECK(planner.last_move().from() == start);
      CHECK(planner.last_move().to() == planner.joints());
    }
  }
}

SCENARIO("a retiming pass over a spiral, repeated") {
  const ArmConfig arm;
  const PlannerConfig config;
  KinematicMotionPlanner planner(arm, config);
  const Vec2 fiducial(0.0, 0.34);
  // Start the plan with the arm already over the fiducial, as algorithm 1 does.
  planner.begin();
  REQUIRE(planner.next(fiducial).reachable);
  planner.set_start(planner.joints());
  const std::vector<Vec2> spiral = spiral_around(fiducial);
  REQUIRE(spiral.size() >= 30);

  std::vector<double> first_pass;
  std::vector<double> second_pass;
  int unreachable = 0;
  int off_target = 0;
  int wrong_time = 0;
  for (std::vector<double>* pass : {&first_pass, &second_pass}) {
    planner.begin();
    JointVector previous = planner.joints();
    for (const Vec2& point : spiral) {
      const MoveTime m = planner.next(point);
      pass->push_back(m.seconds);
      if (!m.reachable) {
        ++unreachable;
        continue;
      }
      const ToolPose tool = tool_pose_in_base(arm, planner.joints());
      const Vec3 goal(point.x(), point.y(), config.search_height);
      off_target += (tool.position - goal).norm() <= 0.1e-3 ? 0 : 1;
      const double expected =
          expected_move_time(previous, planner.joints(), 1.0, 4.0) + config.settle_time;
      wrong_time += std::abs(m.seconds - expected) <= 1e-12 ? 0 : 1;
      previous = planner.joints();
    }
  }
  THEN("every point is reached and timed by the law from the previous point") {
    CHECK(unreachable == 0);
    CHECK(off_target == 0);
    CHECK(wrong_time == 0);
  }
  THEN("begin() restarts from the same configuration: the second pass repeats the first") {
    CHECK(first_pass == second_pass);
  }
  THEN("12 mm steps take a fraction of a second, not the seconds of a long move") {
    for (std::size_t k = 1; k < first_pass.size(); ++k) {
      CHECK(first_pass[k] > config.settle_time);
      CHECK(first_pass[k] < config.settle_time + 0.5);
    }
  }
}

SCENARIO("an unreachable target is reported and skipped") {
  const ArmConfig arm;
  const PlannerConfig config;
  KinematicMotionPlanner planner(arm, config);
  planner.begin();
  const Vec2 first(0.0, 0.30);
  REQUIRE(planner.next(first).reachable);
  const JointVector after_first = planner.joints();

  const MoveTime far = planner.next(Vec2(0.0, 1.2));
  THEN("it is unreachable, takes no time and leaves the arm where it was") {
    CHECK_FALSE(far.reachable);
    CHECK(far.seconds == 0.0);
    CHECK(planner.joints() == after_first);
    CHECK(planner.last_move().duration() == 0.0);
  }
  THEN("the next reachable target's move starts from the last reachable point") {
    const MoveTime next = planner.next(Vec2(0.012, 0.30));
    REQUIRE(next.reachable);
    CHECK(planner.last_move().from() == after_first);
    CHECK(next.seconds ==
          Approx(expected_move_time(after_first, planner.joints(), 1.0, 4.0) + config.settle_time)
              .margin(1e-12));
  }
  THEN("a target inside the inner limit, next to the mount, is unreachable too") {
    CHECK_FALSE(planner.next(Vec2(arm.mount.x, arm.mount.y + 0.02)).reachable);
  }
}

SCENARIO("the planner's last move is the trajectory the simulator executes") {
  const ArmConfig arm;
  KinematicMotionPlanner planner(arm, PlannerConfig{});
  planner.begin();
  REQUIRE(planner.next(Vec2(-0.05, 0.33)).reachable);
  planner.set_start(planner.joints());
  planner.begin();
  const Vec2 target(-0.038, 0.33);
  REQUIRE(planner.next(target).reachable);
  const SynchronizedMove& move = planner.last_move();
  THEN("at 1 kHz the tool runs from the old point to the new one, staying pointed down") {
    double worst_tilt = 0.0;
    double farthest_from_chord = 0.0;
    const Vec3 a = tool_pose_in_base(arm, move.from()).position;
    const Vec3 b = tool_pose_in_base(arm, move.to()).position;
    for (double t = 0.0; t <= move.duration(); t += 1e-3) {
      const ToolPose tool = tool_pose_in_base(arm, move.position(t));
      worst_tilt = std::max(worst_tilt, tool_axis_angle_from_down(tool));
      const Vec3 along = tool.position - a;
      const Vec3 chord = (b - a).normalized();
      farthest_from_chord =
          std::max(farthest_from_chord, (along - along.dot(chord) * chord).norm());
    }
    // A 12 mm move bends the joint-space path only slightly away from the straight chord.
    CHECK(worst_tilt < 0.01);
    CHECK(farthest_from_chord < 2e-3);
    CHECK((b - Vec3(target.x(), target.y(), 0.10)).norm() <= 0.1e-3);
  }
}

SCENARIO("begin() and next() do not allocate") {
  const ArmConfig arm;
  KinematicMotionPlanner planner(arm, PlannerConfig{});
  const std::vector<Vec2> spiral = spiral_around(Vec2(0.05, 0.35));
  std::vector<MoveTime> times(spiral.size() + 1);  // allocated before the guard
  const Vec2 unreachable(0.0, 1.5);
  const std::size_t allocations = count_allocations([&] {
    for (int pass = 0; pass < 5; ++pass) {
      planner.begin();
      for (std::size_t k = 0; k < spiral.size(); ++k) {
        times[k] = planner.next(spiral[k]);
      }
      times[spiral.size()] = planner.next(unreachable);
    }
  });
  CHECK(allocations == 0);
  CHECK(times[0].reachable);
  CHECK_FALSE(times[spiral.size()].reachable);
}

SCENARIO("nonsense planner values are refused at construction") {
  PlannerConfig config;
  config.settle_time = -0.1;
  CHECK_THROWS_AS(KinematicMotionPlanner(ArmConfig{}, config), std::invalid_argument);
}

SCENARIO("a planner given the mission's reach refuses targets outside it without solving IK") {
  const ArmConfig arm;
  PlannerConfig config;
  config.reach = compute_reach(ToolDownIk(arm));
  REQUIRE(config.reach.valid);
  KinematicMotionPlanner planner(arm, config);
  const Vec2 axis = mount_axis_in_base(arm.mount);
  // Straight out to +y of the mount axis (bearing 90 deg, inside the sector).
  const Vec2 inside = axis + Vec2(0.0, config.reach.outer_radius - 0.005);
  const Vec2 outside = axis + Vec2(0.0, config.reach.outer_radius + 0.005);
  planner.begin();
  const MoveTime in = planner.next(inside);
  const JointVector after_inside = planner.joints();
  const MoveTime out = planner.next(outside);
  THEN("the target inside is planned and the one outside refused, the joints unchanged") {
    REQUIRE(in.reachable);
    REQUIRE(in.seconds > config.settle_time);
    REQUIRE_FALSE(out.reachable);
    REQUIRE(planner.last_ik().status == IkStatus::kOutOfReach);
    REQUIRE(planner.last_ik().iterations == 0);  // refused before any IK iteration
    REQUIRE(planner.joints() == after_inside);
  }
}
