// The reach of algorithm 1 against the IK it is computed from, an independent geometric bound,
// and the paper's fiducial layout (table 1) under the default mount.

#include <catch2/catch.hpp>
#include <cmath>

#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/forward_kinematics.hpp"
#include "algorithms/kinematics/inverse_kinematics.hpp"
#include "algorithms/kinematics/reach.hpp"

using fidseek::Vec2;
using fidseek::Vec3;
using namespace fidseek::kinematics;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 1e-3;  // m, "just inside" / "just outside"

// Computed once for the whole file: a few thousand IK solves.
const ReachLimits& default_reach() {
  static const ReachLimits limits = compute_reach(ToolDownIk(ArmConfig{}), ReachOptions{});
  return limits;
}

bool ik_reaches(const ToolDownIk& ik, double bearing, double radius, double tool_height) {
  const MountPose& mount = ik.config().mount;
  const Vec3 target_arm =
      base_to_arm(mount, reach_probe_point(mount, bearing, radius, tool_height));
  const IkResult result = ik.solve(target_arm, ik.ready_seed(target_arm));
  if (!result.ok()) {
    return false;
  }
  // The point is reached only if FK says so.
  const ToolPose tool = tool_pose_in_arm(ik.config(), result.joints);
  return (tool.position - target_arm).norm() <= 0.1e-3 && tool_axis_angle_from_down(tool) <= 1e-4;
}

std::vector<double> sector_bearings(const ReachOptions& options) {
  std::vector<double> bearings;
  for (int b = 0; b < options.bearing_count; ++b) {
    bearings.push_back(options.bearing_min + (options.bearing_max - options.bearing_min) * b /
                                                 (options.bearing_count - 1));
  }
  return bearings;
}

}  // namespace

SCENARIO("the reach radius is the edge of what IK reaches with the tool down") {
  const ToolDownIk ik(ArmConfig{});
  const ReachOptions options;
  const ReachLimits& reach = default_reach();
  REQUIRE(reach.valid);
  CHECK(reach.tool_height == options.tool_height);

  THEN("it lies under the stretched-arm bound") {
    // Tool down at 0.10 m above the ground with the plate at 0.24 m: the wrist roll origin is
    // 0.051425 + 0.079425 = 0.13085 m above the tool, so 0.10 + 0.13085 - 0.24 - 0.1775 =
    // -0.18665 m from the shoulder pitch height. The links from the shoulder pitch to the wrist
    // roll are |o3| + |o4| + |o5| + |o6| = 0.12897 + 0.11899 + 0.10057 + 0.07854 = 0.42707 m,
    // and the offsets that turn about the vertical add 0.0205 + 0.026255 + 0.00823 = 0.05499 m:
    // at most sqrt(0.48206^2 - 0.18665^2) = 0.44446 m horizontally.
    CHECK(reach.outer_radius < 0.44446);
    CHECK(reach.inner_radius < reach.outer_radius);
  }
  THEN("IK succeeds just inside r and just outside the inner limit along every bearing") {
    for (const double bearing : sector_bearings(options)) {
      INFO("bearing " << bearing);
      CHECK(ik_reaches(ik, bearing, reach.outer_radius - kMargin, options.tool_height));
      CHECK(ik_reaches(ik, bearing, reach.inner_radius + kMargin, options.tool_height));
    }
  }
  THEN("IK fails just outside r along the bearing that limits it") {
    CHECK_FALSE(
        ik_reaches(ik, reach.limiting_bearing, reach.outer_radius + kMargin, options.tool_height));
  }
  THEN("IK fails just inside the inner limit along the bearing that sets it") {
    REQUIRE(reach.inner_radius > kMargin);
    CHECK_FALSE(ik_reaches(ik, reach.inner_limiting_bearing, reach.inner_radius - kMargin,
                           options.tool_height));
  }
  THEN("IK succeeds everywhere in between (5 mm x 5 deg grid over the sector)") {
    int misses = 0;
    int probes = 0;
    for (double bearing = options.bearing_min; bearing <= options.bearing_max + 1e-9;
         bearing += 5.0 * kPi / 180.0) {
      for (double radius = reach.inner_radius + kMargin; radius <= reach.outer_radius - kMargin;
           radius += 0.005) {
        ++probes;
        misses += ik_reaches(ik, bearing, radius, options.tool_height) ? 0 : 1;
      }
    }
    INFO(probes << " probes");
    CHECK(misses == 0);
  }
}

SCENARIO("the reach is measured about the mount axis") {
  GIVEN("the arm mounted elsewhere on the deck at the same plate height") {
    ArmConfig moved;
    moved.mount.x = -0.07;
    moved.mount.y = 0.03;
    moved.mount.yaw = 0.2;
    ReachOptions options;
    options.bearing_min += 0.2;  // the same sector relative to the arm
    options.bearing_max += 0.2;
    const ReachLimits reach = compute_reach(ToolDownIk(moved), options);
    THEN("the radii are the same: they depend on the arm, not on where it stands") {
      REQUIRE(reach.valid);
      CHECK(reach.outer_radius == Approx(default_reach().outer_radius).margin(0.2e-3));
      CHECK(reach.inner_radius == Approx(default_reach().inner_radius).margin(0.2e-3));
    }
  }
  GIVEN("a higher search height") {
    ReachOptions options;
    options.tool_height = 0.20;
    const ReachLimits reach = compute_reach(ToolDownIk(ArmConfig{}), options);
    THEN("the tool, closer to the shoulder's height, reaches farther") {
      REQUIRE(reach.valid);
      CHECK(reach.outer_radius > default_reach().outer_radius);
    }
  }
}

SCENARIO("the reach test for a ground point of the base frame") {
  const MountPose mount;  // default: (0, 0.10), plate 0.24 m
  const ReachLimits& reach = default_reach();
  const Vec2 axis = mount_axis_in_base(mount);
  const double r = reach.outer_radius;
  THEN("points just inside r pass and just outside fail") {
    CHECK(within_reach(reach, mount, axis + Vec2(0.0, r - kMargin)));
    CHECK_FALSE(within_reach(reach, mount, axis + Vec2(0.0, r + kMargin)));
    const double c = std::cos(kPi / 4);
    CHECK(within_reach(reach, mount, axis + (r - kMargin) * Vec2(c, c)));
    CHECK_FALSE(within_reach(reach, mount, axis + (r + kMargin) * Vec2(c, c)));
  }
  THEN("points inside the inner limit fail") {
    CHECK_FALSE(within_reach(reach, mount, axis + Vec2(0.0, reach.inner_radius - kMargin)));
    CHECK(within_reach(reach, mount, axis + Vec2(0.0, reach.inner_radius + kMargin)));
  }
  THEN("points outside the probed sector fail (the -y side, behind the shoulder roll's range)") {
    CHECK_FALSE(within_reach(reach, mount, axis + Vec2(0.0, -0.25)));
    CHECK_FALSE(within_reach(reach, mount, axis + Vec2(0.25, 0.0)));  // bearing 0 < 30 deg
  }
  THEN("an invalid reach admits nothing") {
    CHECK_FALSE(within_reach(ReachLimits{}, mount, axis + Vec2(0.0, 0.25)));
  }
}

SCENARIO("the paper's fiducials come into reach of a base driving along x") {
  // Table 1: y_i = 0.32 .. 0.37 m in W; the base drives along W's x at y = 0, heading 0, so a
  // fiducial is at (x_i - x_b, y_i) in B.
  const MountPose mount;
  const ReachLimits& reach = default_reach();
  for (const double y : {0.32, 0.34, 0.37}) {
    INFO("fiducial y = " << y);
    THEN("abeam of the mount it is in reach, and also 0.2 m before and after") {
      CHECK(within_reach(reach, mount, Vec2(0.0, y)));
      CHECK(within_reach(reach, mount, Vec2(0.2, y)));
      CHECK(within_reach(reach, mount, Vec2(-0.2, y)));
    }
    THEN("the 4 cm search disc abeam of the mount is in reach") {
      CHECK(within_reach(reach, mount, Vec2(0.0, y - 0.04)));
      CHECK(within_reach(reach, mount, Vec2(0.0, y + 0.04)));
    }
  }
}
