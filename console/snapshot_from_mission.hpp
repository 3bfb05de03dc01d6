#pragma once
// Fills the mission's part of a ConsoleSnapshot from the mission and the step just made, so
// the firmware only adds what the mission does not know (links, loop timing, e-stop).

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "algorithms/mission/mission_io.hpp"
#include "console/console_snapshot.hpp"

namespace fidseek::console {

// After mission.step(inputs, outputs): phase, method and speed, the believed base (odometry
// before the first step, the mission's belief after it), layout and records, the current
// fiducial, the plan's search points in W with how many were started, the tool's ground point
// (believed base plus the forward kinematics of the measured joints, when the arm is known)
// and the step's events. The run clock (run_time) is the mission's; snapshot.time, the session
// clock, is left to the caller.
void fill_from_mission(const mission::FiducialSearchMission& mission,
                       const mission::MissionInputs& inputs, const mission::MissionOutputs& outputs,
                       ConsoleSnapshot& snapshot);

// Time until the run ends by itself, s: the mount axis driving at the commanded speed until it
// is the reach radius r past the last fiducial (the latest it can leave reach). -1 when no run
// is going or the base is unknown.
[[nodiscard]] double estimated_time_left(const mission::FiducialSearchMission& mission,
                                         const ConsoleSnapshot& snapshot);

}  // namespace fidseek::console
