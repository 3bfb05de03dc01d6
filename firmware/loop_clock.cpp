#include "firmware/loop_clock.hpp"

#include <cmath>

namespace fidseek::firmware {

double MonotonicClock::monotonic_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  // Division, not * 1e-9: the same conversion as the sensor's edge timestamps.
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) / 1e9;
}

void MonotonicClock::sleep_until(double deadline_s) {
  // Absolute deadlines: the period does not drift with the time the cycle body took.
  double whole = 0.0;
  const double fraction = std::modf(deadline_s, &whole);
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(whole);
  ts.tv_nsec = static_cast<long>(fraction * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_sec += 1;
    ts.tv_nsec -= 1000000000L;
  }
  // EINTR (a signal) returns early; the loop checks its stop flag next.
  static_cast<void>(clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr));
}

}  // namespace fidseek::firmware
