#pragma once
// Fixed-size Eigen types used across the core. SI units throughout: metres, seconds, radians.

#include <Eigen/Core>
#include <cmath>

namespace fidseek {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;

// Rotation of a ground-plane vector by heading theta (rad, counter-clockwise, z up).
inline Vec2 rotate(double theta, const Vec2& v) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace fidseek
