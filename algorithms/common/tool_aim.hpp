#pragma once
// A search point with a tool tilt (the 6DOF search, issue 12): where the beam crosses the
// ground plane of B, and how the tool leans.
//
// Lean: the horizontal displacement of the tool axis per unit of height, measured upward from
// the beam's ground crossing toward the sensor, lambda = (tan of the tilt about y, tan of the
// tilt about x), B. A tool at height h then stands at g + h lambda and its beam points along
// (-lambda, -1) / |(lambda, 1)|. A tube leaning by tau (the same convention, upward from its
// reflector) is seen with its whole aperture when lambda = tau (collimator.hpp).
//
// The paper's searches are ToolAims with lambda = 0; they keep their plain Vec2 points.

#include "algorithms/common/geometry.hpp"

namespace fidseek {

struct ToolAim {
  Vec2 ground = Vec2::Zero();  // m, B
  Vec2 lean = Vec2::Zero();    // tan, B
};

// What the retiming (alg. 2) needs of a point type: finiteness, and how far apart two points'
// ground crossings are (eq. 7 moves only the ground crossing: the base's motion does not tilt
// the tool).
[[nodiscard]] inline bool finite_point(const Vec2& p) { return p.allFinite(); }
[[nodiscard]] inline bool finite_point(const ToolAim& p) {
  return p.ground.allFinite() && p.lean.allFinite();
}
[[nodiscard]] inline double squared_shift(const Vec2& a, const Vec2& b) {
  return (a - b).squaredNorm();
}
[[nodiscard]] inline double squared_shift(const ToolAim& a, const ToolAim& b) {
  return (a.ground - b.ground).squaredNorm();
}

// The ground crossing and the lean of either point type (a Vec2 is a tool-down point).
[[nodiscard]] inline const Vec2& ground_of(const Vec2& p) { return p; }
[[nodiscard]] inline const Vec2& ground_of(const ToolAim& p) { return p.ground; }
[[nodiscard]] inline Vec2 lean_of_point(const Vec2& /*p*/) { return Vec2::Zero(); }
[[nodiscard]] inline Vec2 lean_of_point(const ToolAim& p) { return p.lean; }

// The tool axis (unit, pointing along the beam, B) of a lean.
[[nodiscard]] inline Vec3 beam_axis(const Vec2& lean) {
  return Vec3(-lean.x(), -lean.y(), -1.0).normalized();
}
// The lean of a tool axis pointing down (a_z < 0): a = -(lambda, 1) k, so lambda = a_xy / a_z.
[[nodiscard]] inline Vec2 lean_of(const Vec3& axis) {
  return Vec2(axis.x() / axis.z(), axis.y() / axis.z());
}

}  // namespace fidseek
