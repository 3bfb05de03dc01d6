#pragma once
// The Cyton 1500's forward kinematics (algorithms/kinematics) behind the world's ToolKinematics
// seam, and the arm configuration a scenario describes.

#include "algorithms/kinematics/arm_config.hpp"
#include "simulation/world/scenario.hpp"
#include "simulation/world/tool_kinematics.hpp"

namespace fidseek::sim {

class CytonToolKinematics final : public ToolKinematics {
 public:
  explicit CytonToolKinematics(const kinematics::ArmConfig& config);

  // Tool point and tool axis (column 2 of the tool frame: straight down when the tool points
  // down) in B, through the configured mount.
  [[nodiscard]] ToolRay tool_in_base(const JointVector& q) const override;
  // The length of the whole chain from the first joint to the tool point (sum of the URDF
  // offsets): no joint axis is farther from the tool than that.
  [[nodiscard]] double lever_bound() const override { return lever_bound_; }

  [[nodiscard]] const kinematics::ArmConfig& config() const { return config_; }

 private:
  kinematics::ArmConfig config_;
  double lever_bound_;
};

// The Cyton configuration with the scenario's mount and the planner's joint speed and
// acceleration (the robot's configuration; the world's servos may differ, [servos]).
[[nodiscard]] kinematics::ArmConfig arm_config(const Scenario& scenario);

}  // namespace fidseek::sim
