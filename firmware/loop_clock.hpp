#pragma once
// The control loop's time source: CLOCK_MONOTONIC and clock_nanosleep(TIMER_ABSTIME) on the
// robot, a scripted clock in tests (so stall detection is tested without timing anything).

#include <ctime>

namespace fidseek::firmware {

class LoopClock {
 public:
  virtual ~LoopClock() = default;
  [[nodiscard]] virtual double now() = 0;  // s
  // Sleeps until the absolute time `deadline_s` (returns early on a signal).
  virtual void sleep_until(double deadline_s) = 0;

 protected:
  LoopClock() = default;
  LoopClock(const LoopClock&) = default;
  LoopClock& operator=(const LoopClock&) = default;
};

class MonotonicClock final : public LoopClock {
 public:
  [[nodiscard]] double now() override { return monotonic_seconds(); }
  void sleep_until(double deadline_s) override;

  [[nodiscard]] static double monotonic_seconds();
};

}  // namespace fidseek::firmware
