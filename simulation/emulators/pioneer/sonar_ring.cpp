#include "simulation/emulators/pioneer/sonar_ring.hpp"

#include <algorithm>
#include <cmath>

namespace fidseek::sim {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kBeamEdge_rad = 10.0 * kDeg;

constexpr SonarPose pose(double x_mm, double y_mm, double heading_deg) {
  return SonarPose{x_mm * 1e-3, y_mm * 1e-3, heading_deg * kDeg};
}

}  // namespace

const std::array<SonarPose, kSonarCount>& p3dx_sonar_poses() {
  static const std::array<SonarPose, kSonarCount> poses{
      {pose(69, 136, 90), pose(114, 119, 50), pose(148, 78, 30), pose(166, 27, 10),
       pose(166, -27, -10), pose(148, -78, -30), pose(114, -119, -50), pose(69, -136, -90),
       pose(-157, -136, -90), pose(-203, -119, -130), pose(-237, -78, -150), pose(-255, -27, -170),
       pose(-255, 27, 170), pose(-237, 78, 150), pose(-203, 119, 130), pose(-157, 136, 90)}};
  return poses;
}

double ray_range_m(double x_m, double y_m, double heading_rad, const ObstacleSegment* segments,
                   std::size_t count) {
  // Ray p + t d (t >= 0) against segment a + s (b - a), s in [0, 1]: solve with 2-D cross
  // products, t = (a - p) x e / (d x e), s = (a - p) x d / (d x e), e = b - a.
  const double dx = std::cos(heading_rad);
  const double dy = std::sin(heading_rad);
  double best = kSonarMaxRange_m;
  for (std::size_t i = 0; i < count; ++i) {
    const ObstacleSegment& g = segments[i];
    const double ex = g.bx_m - g.ax_m;
    const double ey = g.by_m - g.ay_m;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-12) {
      continue;  // parallel
    }
    const double wx = g.ax_m - x_m;
    const double wy = g.ay_m - y_m;
    const double t = (wx * ey - wy * ex) / denom;
    const double s = (wx * dy - wy * dx) / denom;
    if (t >= 0.0 && s >= 0.0 && s <= 1.0) {
      best = std::min(best, t);
    }
  }
  return best;
}

void sonar_ranges_mm(double x_m, double y_m, double theta_rad, const ObstacleSegment* segments,
                     std::size_t count, std::array<std::uint16_t, kSonarCount>& out) {
  const double c = std::cos(theta_rad);
  const double s = std::sin(theta_rad);
  const std::array<SonarPose, kSonarCount>& poses = p3dx_sonar_poses();
  for (std::size_t k = 0; k < kSonarCount; ++k) {
    const SonarPose& p = poses[k];
    const double sx = x_m + c * p.x_m - s * p.y_m;
    const double sy = y_m + s * p.x_m + c * p.y_m;
    const double axis = theta_rad + p.heading_rad;
    double range = kSonarMaxRange_m;
    for (const double offset : {-kBeamEdge_rad, 0.0, kBeamEdge_rad}) {
      range = std::min(range, ray_range_m(sx, sy, axis + offset, segments, count));
    }
    out[k] = static_cast<std::uint16_t>(std::lround(std::min(range, kSonarMaxRange_m) * 1e3));
  }
}

}  // namespace fidseek::sim
