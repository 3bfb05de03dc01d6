#include "firmware/control_loop.hpp"

#include <cmath>
#include <cstdio>

#include "firmware/message_text.hpp"

namespace fidseek::firmware {

std::size_t format_loop_statistics(std::uint64_t cycle, double time, const CycleStatistics& s,
                                   char* buffer, std::size_t size) {
  const int n = std::snprintf(
      buffer, size, "P %llu %.17g %llu %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %llu\n",
      static_cast<unsigned long long>(cycle), time, static_cast<unsigned long long>(s.cycles()),
      s.period().mean(), s.period().min(), s.period().max(), s.jitter_rms(), s.jitter_max(),
      s.latency().mean(), s.latency().max(), s.work().mean(), s.work().max(),
      static_cast<unsigned long long>(s.overruns()));
  return (n < 0 || static_cast<std::size_t>(n) >= size) ? 0 : static_cast<std::size_t>(n);
}

ControlLoop::ControlLoop(ControlCycle& cycle, const ControlConfig& config, LoopClock& clock,
                         OperatorConsole* console, RecordSink* log, bool (*stop_flag)())
    : cycle_(cycle),
      config_(config),
      clock_(clock),
      console_(console),
      log_(log),
      stop_flag_(stop_flag),
      period_(1.0 / config.rate_hz),
      statistics_(1.0 / config.rate_hz) {}

void ControlLoop::log_statistics(double now_s) {
  const std::size_t n = format_loop_statistics(cycle_.cycles(), now_s - cycle_.epoch(), statistics_,
                                               line_, sizeof line_);
  if (log_ != nullptr && n > 0) {
    static_cast<void>(log_->write(line_, n, false));
  }
}

RunOutcome ControlLoop::run() {
  const double start = clock_.now();
  double deadline = start;
  const auto cycles_per_report = static_cast<std::uint64_t>(std::llround(config_.rate_hz));
  char text[128];
  for (;;) {
    clock_.sleep_until(deadline);
    const double woke = clock_.now();
    if (stop_flag_ != nullptr && stop_flag_()) {
      cycle_.safe_stop(woke, RunOutcome::kSignalled, "signal", "SIGINT or SIGTERM received");
      break;
    }
    const double late = woke - deadline;
    if (late > config_.stall_after_s) {
      format_message(text, sizeof text, "cycle started %.1f ms late (limit %.1f ms)", late * 1e3,
                     config_.stall_after_s * 1e3);
      cycle_.safe_stop(woke, RunOutcome::kLoopStalled, "loop", text);
      break;
    }
    OperatorIntent intent = OperatorIntent::kNone;
    if (console_ != nullptr) {
      LoopView view;
      view.time = woke - cycle_.epoch();
      view.outcome = cycle_.outcome();
      view.stop_reason = cycle_.stop_reason();
      view.mission = &cycle_.mission();
      view.inputs = &cycle_.inputs();
      view.outputs = &cycle_.outputs();
      view.statistics = &statistics_;
      intent = console_->poll(view);
    }
    const RunOutcome outcome = cycle_.step(woke, intent);
    const double done = clock_.now();
    statistics_.record(deadline, woke, done);
    if (statistics_.cycles() % cycles_per_report == 0) {
      log_statistics(done);
    }
    if (outcome != RunOutcome::kRunning) {
      break;
    }
    if (done - deadline > config_.stall_after_s) {
      // The body itself stalled (a device call blocked): caught here, before the next deadline
      // is moved past the gap.
      format_message(text, sizeof text,
                     "cycle ended %.1f ms after its start was due (limit %.1f ms)",
                     (done - deadline) * 1e3, config_.stall_after_s * 1e3);
      cycle_.safe_stop(done, RunOutcome::kLoopStalled, "loop", text);
      break;
    }
    if (done - start > config_.max_run_s) {
      format_message(text, sizeof text, "the run took longer than %.0f s", config_.max_run_s);
      cycle_.safe_stop(done, RunOutcome::kTimedOut, "loop", text);
      break;
    }
    deadline += period_;
    while (deadline <= done) {
      deadline += period_;  // missed deadlines are skipped, not caught up in a burst
    }
  }
  log_statistics(clock_.now());
  return cycle_.outcome();
}

}  // namespace fidseek::firmware
