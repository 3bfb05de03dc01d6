#pragma once
// The seam between the world and an arm model: where the tool point is and where the tool axis
// (the sensor's beam) points, in the base frame B, for a joint vector. The arm mount offset from
// B to the arm frame A belongs to the implementation. Implementations must not allocate.
//
// The world calls it with the true joint vector (commanded motion plus the per-run joint offset
// errors), so the kinematic model itself is taken as exact; the Cyton's forward kinematics in
// algorithms/kinematics plugs in through an adapter (see cyton_tool_kinematics.hpp when present).

#include "algorithms/common/geometry.hpp"

#include <Eigen/Core>
#include <cstddef>

namespace fidseek::sim {

constexpr std::size_t kArmJoints = 7;
using JointVector = Eigen::Matrix<double, static_cast<int>(kArmJoints), 1>;

struct ToolRay {
  Vec3 position = Vec3::Zero();      // tool point in B (m)
  Vec3 axis = Vec3(0.0, 0.0, -1.0);  // unit tool axis in B, the beam direction
};

class ToolKinematics {
 public:
  virtual ~ToolKinematics() = default;
  [[nodiscard]] virtual ToolRay tool_in_base(const JointVector& q) const = 0;
};

}  // namespace fidseek::sim
