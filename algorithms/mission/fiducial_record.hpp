#pragma once
// What algorithm 1 records per fiducial (paper sec. 2.1: interception, search time t_i and
// position error e_i), plus what the console and the run log show.

#include <cstdint>

#include "algorithms/common/geometry.hpp"

namespace fidseek::mission {

enum class FiducialState : std::uint8_t {
  kPending,      // not yet in reach
  kApproaching,  // moving to its expected position
  kSearching,    // running a search plan
  kIntercepted,  // the sensor fired over it
  kMissed,       // it left reach behind the arm, or where it cannot come back, without a hit
};

const char* to_string(FiducialState state);

struct FiducialRecord {
  FiducialState state = FiducialState::kPending;
  double approach_time = -1.0;   // s: entered reach, approach began
  double arrival_time = -1.0;    // s: arm arrived at the expected position
  double intercept_time = -1.0;  // s: the sensor's rising edge
  // t_i: from arrival at the expected position to interception (0 when the sensor fired on the
  // way there or on arrival), s.
  double search_time = 0.0;
  // e_i: distance between p_i and where the robot believed its tool's ground point was when
  // the sensor fired (its own base estimate plus the arm's forward kinematics), m. This is the
  // positioning error the calibration measures.
  double position_error = 0.0;
  Vec2 believed_tool_point = Vec2::Zero();  // W, at interception
  int points_tried = 0;                     // search points reached (the approach not counted)
  int plans = 0;                            // search plans made (replans included)
};

}  // namespace fidseek::mission
