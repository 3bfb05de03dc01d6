#pragma once
// The P3-DX's 16 sonars and their ranges against straight obstacles (walls, the artifact's
// outline). Sonar poses in the base frame (x forward, y left, mm -> m): the front array at
// 90, 50, 30, 10, -10, -30, -50, -90 deg (numbers 0..7, clockwise from the front left), the rear
// array mirrored (8..15) (reference/pioneer-arcos.md "Sonar in the SIP"; positions after the
// P3-DX sonar figure of the Pioneer 3 Operations Manual, re-measure on the robot). A sonar's
// range is the nearest obstacle along three rays across its beam (axis and +-10 deg of the
// ~30 deg cone), capped at 5 m, which a SIP reports as 5000 mm "no echo".

#include <array>
#include <cstddef>
#include <cstdint>

namespace fidseek::sim {

inline constexpr std::size_t kSonarCount = 16;
inline constexpr double kSonarMaxRange_m = 5.0;
inline constexpr std::uint16_t kSonarNoEcho_mm = 5000;

struct SonarPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

struct ObstacleSegment {
  double ax_m = 0.0;
  double ay_m = 0.0;
  double bx_m = 0.0;
  double by_m = 0.0;
};

[[nodiscard]] const std::array<SonarPose, kSonarCount>& p3dx_sonar_poses();

// Distance (m) from (x, y) along heading to the nearest segment, or kSonarMaxRange_m.
[[nodiscard]] double ray_range_m(double x_m, double y_m, double heading_rad,
                                 const ObstacleSegment* segments, std::size_t count);

// The 16 ranges (mm, 5000 = no echo) for a base at (x, y, theta) in the obstacles' frame.
void sonar_ranges_mm(double x_m, double y_m, double theta_rad, const ObstacleSegment* segments,
                     std::size_t count, std::array<std::uint16_t, kSonarCount>& out);

}  // namespace fidseek::sim
