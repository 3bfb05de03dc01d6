#pragma once
// The reach of algorithm 1 (paper sec. 2.1: "let r represent the maximum distance that can be
// reached by the manipulator at a certain orientation"), computed from the kinematics.
//
// What r is, exactly: the tool pointing straight down with its origin at tool_height above the
// ground, r is the largest horizontal distance from the arm's vertical mount axis (the vertical
// line through A's origin, at (mount.x, mount.y) in B) at which ToolDownIk converges, searched
// along each of bearing_count bearings evenly spaced over [bearing_min, bearing_max] (bearings
// are angles about the mount axis in B, counter-clockwise from B's x), and r is the smallest of
// those per-bearing radii. The inner limit is likewise the largest per-bearing smallest radius
// (0 if the tool reaches the mount axis itself). Each probe is a cold start from
// ToolDownIk::ready_seed(). Between the inner limit and r, along each probed bearing, IK from
// that seed succeeds: the reach test below is the paper's ||p_b - p_i|| <= r with p_b taken at
// the mount axis rather than the base centre, restricted to the probed sector.
//
// The default sector, bearings 30 .. 150 deg, is where the fiducials of table 1 are seen from a
// base driving along +x with the arm mounted toward +y: a fiducial 0.22 .. 0.27 m to the side of
// the mount axis enters a reach of ~0.356 m at a bearing of 38 .. 49 deg and leaves it at
// 131 .. 142 deg (search points 4 cm nearer the mount: 30 deg at the earliest). Computing the reach
// runs a few thousand IK solves: do it once at start-up.

#include "algorithms/common/geometry.hpp"
#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/inverse_kinematics.hpp"

namespace fidseek::kinematics {

struct ReachOptions {
  double tool_height = kDefaultSearchHeight;  // m above the ground in B (the search height)
  double bearing_min = 0.5235987755982988;    // rad (30 deg)
  double bearing_max = 2.6179938779914944;    // rad (150 deg)
  int bearing_count = 9;                      // every 15 deg
  double scan_step = 0.01;                    // m, coarse scan outward from the mount axis
  double scan_max = 0.8;                      // m, scan range (beyond any Cyton reach)
  double tolerance = 0.1e-3;                  // m, bisection stops when the bracket is this small
};

struct ReachLimits {
  bool valid = false;                   // false if some bearing had no reachable radius at all
  double outer_radius = 0.0;            // r, m
  double inner_radius = 0.0;            // m, 0 if there is no inner limit
  double limiting_bearing = 0.0;        // rad, the bearing whose outer radius is r
  double inner_limiting_bearing = 0.0;  // rad, the bearing whose inner radius is inner_radius
  double tool_height = 0.0;             // m, as computed for
  double bearing_min = 0.0;             // rad, sector the limits hold in
  double bearing_max = 0.0;
};

// Outer and inner reachable radius along one bearing (in B, about the mount axis), by a coarse
// scan and bisection of both edges; both 0 and valid false if nothing along it is reachable.
struct RadialReach {
  bool valid = false;
  double inner_radius = 0.0;
  double outer_radius = 0.0;
};
[[nodiscard]] RadialReach compute_radial_reach(const ToolDownIk& ik, double bearing,
                                               const ReachOptions& options);

// The reach over the sector (see the top of this file).
[[nodiscard]] ReachLimits compute_reach(const ToolDownIk& ik,
                                        const ReachOptions& options = ReachOptions{});

// The ground point (B) at horizontal distance radius and the given bearing from the mount axis,
// raised to tool_height: the target a probe solves for.
[[nodiscard]] Vec3 reach_probe_point(const MountPose& mount, double bearing, double radius,
                                     double tool_height);

// Whether a ground-plane point of B (a fiducial seen from the base) is in reach:
// inner_radius <= |point - mount axis| <= outer_radius and its bearing is in the sector.
[[nodiscard]] bool within_reach(const ReachLimits& limits, const MountPose& mount,
                                const Vec2& point_base);

}  // namespace fidseek::kinematics
