#pragma once
// What the operator asked for at the console. The firmware polls these from the ConsoleModel
// every control cycle and acts on them; the console itself never commands the robot.

#include <cstdint>

#include "algorithms/mission/mission_config.hpp"

namespace fidseek::console {

enum class IntentKind : std::uint8_t {
  kNone,
  kEmergencyStop,       // stop the base and hold the arm now, whatever is going on
  kAbort,               // end the run in progress as aborted (OperatorRequest::kAbort)
  kQuit,                // leave the program (after stopping the robot)
  kStartRun,            // start a run with `method` at `speed`
  kResetEmergencyStop,  // the operator confirmed the e-stop reset: motors on, nothing moves
  kParkArm,             // between runs: the arm to its park pose, away from the tubes
};

const char* to_string(IntentKind kind);

struct OperatorIntent {
  IntentKind kind = IntentKind::kNone;
  // Only for kStartRun.
  mission::SearchMethod method = mission::SearchMethod::kStochastic;
  double speed = 0.0;  // v_b, m/s
};

}  // namespace fidseek::console
