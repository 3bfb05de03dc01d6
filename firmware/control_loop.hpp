#pragma once
// The fixed-rate control loop: absolute deadlines on CLOCK_MONOTONIC (clock_nanosleep with
// TIMER_ABSTIME), one ControlCycle per period, its timing measured every cycle.
//
// Rate: 100 Hz (10 ms), configurable. Why: the arm's bus traffic per cycle, one SYNC_WRITE of
// goal + speed to 7 servos and one BULK_READ of position/speed/load, is ~1.6 ms on the wire at
// 1 Mbps (reference/cyton-dynamixel.md, "Timing"), so 10 ms leaves ample room for the USB
// adapter's 1 ms latency and a retry; the Pioneer sends a SIP every 100 ms, so the base is
// sampled ten times per SIP and never misses one; at the paper's search speeds (tool moves of
// ~1 rad/s on 0.3 m links, base 1-3 cm/s) the tool travels at most a few mm per cycle, well
// inside the 12.7 mm collimator aperture, and sensor edges carry their own kernel timestamps
// anyway. The simulator steps the mission at the same period (sim RunOptions::control_period).
//
// Per cycle: sleep until the deadline; stop flag (SIGINT/SIGTERM) -> safe stop; started later
// than stall_after_s -> safe stop (a stalled loop); console intent; cycle body; statistics;
// a P record every second; max_run_s -> safe stop. A late cycle skips the deadlines it missed
// rather than running a burst of catch-up cycles.

#include <cstdint>

#include "firmware/control_cycle.hpp"
#include "firmware/cycle_statistics.hpp"
#include "firmware/firmware_config.hpp"
#include "firmware/loop_clock.hpp"
#include "firmware/operator_console.hpp"
#include "firmware/record_sink.hpp"

namespace fidseek::firmware {

class ControlLoop {
 public:
  // `console` and `log` may be null. `stop_flag` is checked every cycle (stop_requested() on the
  // robot; tests pass their own).
  ControlLoop(ControlCycle& cycle, const ControlConfig& config, LoopClock& clock,
              OperatorConsole* console, RecordSink* log, bool (*stop_flag)());

  // Runs until the cycle reports an outcome other than kRunning; returns it.
  [[nodiscard]] RunOutcome run();

  [[nodiscard]] const CycleStatistics& statistics() const { return statistics_; }
  [[nodiscard]] double period() const { return period_; }

 private:
  void log_statistics(double now_s);

  ControlCycle& cycle_;
  ControlConfig config_;
  LoopClock& clock_;
  OperatorConsole* console_;
  RecordSink* log_;
  bool (*stop_flag_)();
  double period_;
  CycleStatistics statistics_;
  char line_[kMaxRecordLength] = {};
};

// "P cycle time cycles period_mean period_min period_max jitter_rms jitter_max latency_mean
// latency_max work_mean work_max overruns" (seconds); 0 when it does not fit.
[[nodiscard]] std::size_t format_loop_statistics(std::uint64_t cycle, double time,
                                                 const CycleStatistics& s, char* buffer,
                                                 std::size_t size);

}  // namespace fidseek::firmware
