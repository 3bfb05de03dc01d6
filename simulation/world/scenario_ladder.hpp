#pragma once
// A difficulty ladder between two worlds: every hidden error of the world (base errors, joint
// offsets, the servos and the bus) interpolated linearly, lambda = 0 the easy world's values,
// 1 the hard world's. The fiducials, the collimators, the experiment and everything the robot
// knows ([robot], [arm], [search]) come from the easy scenario unchanged: the robot is the same
// robot on every rung.

#include "simulation/world/scenario.hpp"

namespace fidseek::sim {

// Throws ScenarioError unless 0 <= lambda <= 1.
[[nodiscard]] Scenario interpolate_worlds(const Scenario& easy, const Scenario& hard,
                                          double lambda);

}  // namespace fidseek::sim
