#pragma once
// SIGINT / SIGTERM as a flag the control loop checks once per cycle (sigaction; the handler
// only stores to a lock-free atomic, which is async-signal-safe). The loop then stops the base,
// holds the arm, logs and closes: a signal never ends the process with the base driving.

namespace fidseek::firmware {

// Installs the handler for SIGINT and SIGTERM (start-up). False if sigaction failed.
[[nodiscard]] bool install_stop_signals();
[[nodiscard]] bool stop_requested();
// Which signal arrived (0 if none).
[[nodiscard]] int stop_signal_number();
// For tests and for a run that follows another in one process.
void clear_stop_request();

}  // namespace fidseek::firmware
