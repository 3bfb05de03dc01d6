#include "algorithms/kinematics/reach.hpp"

#include <algorithm>
#include <cmath>

namespace fidseek::kinematics {

namespace {

bool reachable(const ToolDownIk& ik, const MountPose& mount, double bearing, double radius,
               double tool_height) {
  const Vec3 target_base = reach_probe_point(mount, bearing, radius, tool_height);
  const Vec3 target_arm = base_to_arm(mount, target_base);
  const IkResult result = ik.solve(target_arm, ik.ready_seed(target_arm));
  return result.ok();
}

// Bisection of a bracket [good, bad] (good reachable, bad not; either order along the ray)
// down to the tolerance; returns the last good radius.
double bisect(const ToolDownIk& ik, const MountPose& mount, double bearing, double good, double bad,
              const ReachOptions& options) {
  while (std::abs(bad - good) > options.tolerance) {
    const double middle = 0.5 * (good + bad);
    if (reachable(ik, mount, bearing, middle, options.tool_height)) {
      good = middle;
    } else {
      bad = middle;
    }
  }
  return good;
}

}  // namespace

Vec3 reach_probe_point(const MountPose& mount, double bearing, double radius, double tool_height) {
  return Vec3(mount.x + radius * std::cos(bearing), mount.y + radius * std::sin(bearing),
              tool_height);
}

RadialReach compute_radial_reach(const ToolDownIk& ik, double bearing,
                                 const ReachOptions& options) {
  const MountPose& mount = ik.config().mount;
  RadialReach reach;
  double first_good = -1.0;
  double last_good = -1.0;
  const int steps = static_cast<int>(std::ceil(options.scan_max / options.scan_step));
  for (int k = 0; k <= steps; ++k) {
    const double radius = k * options.scan_step;
    if (reachable(ik, mount, bearing, radius, options.tool_height)) {
      if (first_good < 0.0) {
        first_good = radius;
      }
      last_good = radius;
    }
  }
  if (first_good < 0.0) {
    return reach;
  }
  reach.valid = true;
  reach.outer_radius =
      bisect(ik, mount, bearing, last_good, last_good + options.scan_step, options);
  reach.inner_radius = first_good > 0.0 ? bisect(ik, mount, bearing, first_good,
                                                 first_good - options.scan_step, options)
                                        : 0.0;
  return reach;
}

ReachLimits compute_reach(const ToolDownIk& ik, const ReachOptions& options) {
  ReachLimits limits;
  limits.tool_height = options.tool_height;
  limits.bearing_min = options.bearing_min;
  limits.bearing_max = options.bearing_max;
  if (options.bearing_count < 1 || !(options.scan_step > 0.0) || !(options.scan_max > 0.0) ||
      !(options.tolerance > 0.0) || options.bearing_max < options.bearing_min) {
    return limits;
  }
  limits.valid = true;
  limits.outer_radius = options.scan_max;
  for (int b = 0; b < options.bearing_count; ++b) {
    const double bearing = options.bearing_count == 1
                               ? options.bearing_min
                               : options.bearing_min + (options.bearing_max - options.bearing_min) *
                                                           b / (options.bearing_count - 1);
    const RadialReach along = compute_radial_reach(ik, bearing, options);
    if (!along.valid) {
      limits.valid = false;
      continue;
    }
    if (along.outer_radius < limits.outer_radius) {
      limits.outer_radius = along.outer_radius;
      limits.limiting_bearing = bearing;
    }
    if (along.inner_radius > limits.inner_radius) {
      limits.inner_radius = along.inner_radius;
      limits.inner_limiting_bearing = bearing;
    }
  }
  if (!limits.valid) {
    limits.outer_radius = 0.0;
    limits.inner_radius = 0.0;
  }
  return limits;
}

bool within_reach(const ReachLimits& limits, const MountPose& mount, const Vec2& point_base) {
  if (!limits.valid) {
    return false;
  }
  const Vec2 offset = point_base - mount_axis_in_base(mount);
  const double distance = offset.norm();
  if (distance < limits.inner_radius || distance > limits.outer_radius) {
    return false;
  }
  if (distance == 0.0) {
    return true;  // on the mount axis: no bearing (only possible without an inner limit)
  }
  const double bearing = std::atan2(offset.y(), offset.x());
  // Compare on the circle: the sector may straddle +-pi.
  const double span = limits.bearing_max - limits.bearing_min;
  double from_min = std::remainder(bearing - limits.bearing_min, 2.0 * 3.14159265358979323846);
  if (from_min < 0.0) {
    from_min += 2.0 * 3.14159265358979323846;
  }
  return from_min <= span + 1e-12;
}

}  // namespace fidseek::kinematics
