#include "simulation/world/collimator.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace fidseek::sim {

Collimator::Collimator(const CollimatorGeometry& geometry, const BeamModel& beam)
    : geometry_(geometry),
      beam_(beam),
      clearance_(0.5 * geometry.inner_diameter - beam.radius),
      clearance_sq_(clearance_ * clearance_) {}

BeamVerdict Collimator::evaluate(const Vec2& fiducial, const Beam& beam) const {
  const Vec3& o = beam.origin;
  const Vec3& d = beam.direction;
  if (!(d.z() < 0.0)) {
    return BeamVerdict::kNotPointingDown;
  }
  if (!(o.z() > geometry_.height)) {
    return BeamVerdict::kSensorBelowOpening;
  }
  if (clearance_ < 0.0) {
    return BeamVerdict::kMissesOpening;
  }
  // Crossing of the opening plane z = H: t_top = (H - o_z) / d_z.
  const double t_top = (geometry_.height - o.z()) / d.z();
  const double top_dx = o.x() + t_top * d.x() - fiducial.x();
  const double top_dy = o.y() + t_top * d.y() - fiducial.y();
  if (top_dx * top_dx + top_dy * top_dy > clearance_sq_) {
    return BeamVerdict::kMissesOpening;
  }
  // Crossing of the reflector plane z = 0: t_bot = -o_z / d_z.
  const double t_bot = -o.z() / d.z();
  const double bot_dx = o.x() + t_bot * d.x() - fiducial.x();
  const double bot_dy = o.y() + t_bot * d.y() - fiducial.y();
  if (bot_dx * bot_dx + bot_dy * bot_dy > clearance_sq_) {
    return BeamVerdict::kHitsWall;
  }
  // Range along the beam: |t_bot d| (d need not be unit; the plane tests are scale-free).
  if (t_bot * d.norm() > beam_.max_range) {
    return BeamVerdict::kOutOfRange;
  }
  return BeamVerdict::kSeen;
}

TubePose TubePose::tilted(const Vec3& reflector, const Vec3& axis) {
  TubePose pose;
  pose.reflector = reflector;
  const Vec3 z = axis.normalized();
  Vec3 x = Vec3::UnitX() - z.x() * z;  // W's x, off the axis (the axis is near vertical)
  x.normalize();
  const Vec3 y = z.cross(x);
  pose.world_to_tube.row(0) = x.transpose();
  pose.world_to_tube.row(1) = y.transpose();
  pose.world_to_tube.row(2) = z.transpose();
  pose.upright = reflector.z() == 0.0 && z == Vec3::UnitZ();
  return pose;
}

BeamVerdict Collimator::evaluate(const TubePose& tube, const Beam& beam) const {
  if (tube.upright) {
    return evaluate(Vec2(tube.reflector.x(), tube.reflector.y()), beam);
  }
  Beam local;
  local.origin = tube.world_to_tube * (beam.origin - tube.reflector);
  local.direction = tube.world_to_tube * beam.direction;
  return evaluate(Vec2::Zero(), local);
}

double Collimator::acceptance_half_angle() const {
  if (clearance_ <= 0.0) {
    return 0.0;
  }
  return std::atan(2.0 * clearance_ / geometry_.height);
}

}  // namespace fidseek::sim
