#pragma once
// One mission on the robot (or against fidseek-sim's emulators, which look the same): builds
// the devices from the configuration, brings them up, opens the run log, runs the control loop
// until the mission ends or is stopped, stops and closes everything, writes the summary.
// Start-up and shutdown allocate; the loop in between does not.

#include <cstdio>

#include "firmware/firmware_config.hpp"
#include "firmware/operator_console.hpp"

namespace fidseek::firmware {

enum ExitCode : int {
  kExitCompleted = 0,
  kExitNotCompleted = 1,
  kExitUsage = 2,
  kExitConfiguration = 3,
  kExitStartup = 4,
};

// Runs one mission. The summary JSON goes to `summary_out` (stdout for --headless; may be null)
// and into the run folder; progress and errors go to stderr. `console` may be null (headless).
[[nodiscard]] int run_on_robot(const FirmwareConfig& config, OperatorConsole* console,
                               std::FILE* summary_out);

// The operator console session: devices up once, then runs started from the console ('r', with
// the method and speed chosen there) until the operator quits or a signal arrives. Between runs
// the links are kept alive and shown. Each run has its own run log and summary. kExitCompleted
// when the session ended by the operator's quit, else as run_on_robot().
[[nodiscard]] int run_console_session(const FirmwareConfig& config);

}  // namespace fidseek::firmware
