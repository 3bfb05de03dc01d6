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
#include <limits>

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
  // An upper bound on how far the tool point moves per unit of motion of any one joint (m/rad
  // for a revolute joint: the largest distance from its axis to the tool point). The world uses
  // it to skip the kinematics while the tool is provably far from every fiducial; infinity
  // (the default) turns that off.
  [[nodiscard]] virtual double lever_bound() const;
};

inline double ToolKinematics::lever_bound() const {
  return std::numeric_limits<double>::infinity();
}

}  // namespace fidseek::sim
