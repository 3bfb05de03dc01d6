#pragma once
// One mission on the robot (or against fidseek-sim's emulators, which look the same): builds
// the devices from the configuration, brings them up, opens the run log, runs the control loop
// until the mission ends or is stopped, stops and closes everything, writes the summary.
// Start-up and shutdown allocate; the loop in between does not.

#include <cstdio>

#include "firmware/firmware_config.hpp"
#include "firmware/operator_console.hpp"

namespace fidseek::firmware {

// One code per class of failure, so a script or the systemd unit can tell them apart (unit:
// restart on 4 only; 2, 3 and 5 would fail the same way again).
enum ExitCode : int {
  kExitCompleted = 0,      // the mission completed / the operator quit
  kExitNotCompleted = 1,   // the run ended otherwise (abort, fault, e-stop, signal, time-out)
  kExitUsage = 2,          // the command line, or no terminal for the console
  kExitConfiguration = 3,  // the configuration file or an override
  kExitStartup = 4,        // a device did not come up
  kExitLogFolder = 5,      // the run-log folder cannot be created or written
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
