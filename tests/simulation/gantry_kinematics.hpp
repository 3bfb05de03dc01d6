#pragma once
// A stand-in arm for the world's tests, simple enough that every expected value can be worked
// out by hand: joints 0, 1, 2 place the tool point at (q0, q1, q2) in the base frame B (metres),
// joint 3 tilts the tool axis from straight down toward +x by q3 (radians) and joint 4 toward +y
// by q4: axis = (sin q3 cos q4, sin q4, -cos q3 cos q4).

#include "simulation/world/tool_kinematics.hpp"

#include <cmath>

namespace fidseek::sim::test {

class GantryKinematics final : public ToolKinematics {
 public:
  [[nodiscard]] ToolRay tool_in_base(const JointVector& q) const override {
    ToolRay ray;
    ray.position = Vec3(q(0), q(1), q(2));
    ray.axis =
        Vec3(std::sin(q(3)) * std::cos(q(4)), std::sin(q(4)), -std::cos(q(3)) * std::cos(q(4)));
    return ray;
  }
  // Joints 0-2 move the tool point 1 m per metre; the tilt joints do not move it at all.
  [[nodiscard]] double lever_bound() const override { return 1.0; }
};

}  // namespace fidseek::sim::test
