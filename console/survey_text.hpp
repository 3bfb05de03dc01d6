#pragma once
// The log pane's line for a surveyed artifact: each tube's lean from vertical as the firmware
// configuration gives it ([fiducials] lean_x_rad / lean_y_rad, mission_config.hpp
// TiltConfig::tube_leans), so the operator sees at start-up that the survey was read and how
// far each tube leans, the figure the 6DOF methods will search about:
//
//   surveyed tube leans, deg: f1 5.7 f2 0.0 f3 12.6 (6DOF methods)
//
// A lean (tan per axis, W) is the tube axis's angle from vertical: atan(hypot(tan_x, tan_y)),
// one decimal. The 6DOF methods are bayesian-6dof and spiral-6dof; tool-down ones ignore it.

#include <cstddef>

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/mission/mission_config.hpp"

namespace fidseek::console {

// The line into `out`. False, with out empty, when there are no leans (no survey) or the line
// does not fit out_size. 16 tubes of up to 0.5 rad take 175 characters, a log line's room.
bool format_surveyed_leans(const FixedVector<Vec2, mission::kMaxFiducials>& leans, char* out,
                           std::size_t out_size);

}  // namespace fidseek::console
