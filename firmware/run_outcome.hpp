#pragma once
// How a run ended, and what the operator may ask of a running one.

#include <cstdint>

namespace fidseek::firmware {

enum class RunOutcome : std::uint8_t {
  kRunning,
  kFinished,       // every fiducial intercepted or missed: the mission completed
  kAborted,        // operator abort
  kEmergencyStop,  // operator e-stop (ARCOS E_STOP sent first)
  kSignalled,      // SIGINT / SIGTERM
  kDeviceFault,    // base, arm or sensor failed
  kMissionFault,   // the mission stopped itself (sensor stuck on)
  kLoopStalled,    // a cycle started far later than scheduled
  kTimedOut,       // the run took longer than control.max_run_s
};

[[nodiscard]] const char* to_string(RunOutcome outcome);

// What the console (or a script) asks for this cycle.
enum class OperatorIntent : std::uint8_t {
  kNone,
  kAbort,          // stop the base, hold the arm, end the run as aborted
  kEmergencyStop,  // ARCOS E_STOP at once, then as abort
};

}  // namespace fidseek::firmware
