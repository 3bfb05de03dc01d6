#pragma once
// One change of the photoelectric sensor's output, as the control loop sees it. Header-only so
// the simulator's sensor emulator can share it without linking the driver.
//
// "Fired" means the laser beam is reflected back into the sensor (it sees a retroreflective
// fiducial); the line is then *active*. A rising edge is inactive -> active, a falling edge
// active -> inactive, in the logical sense after any active-low inversion.
//
// Clock: every timestamp is seconds on CLOCK_MONOTONIC of the machine the firmware runs on. The
// GPIO path gets it from the kernel (gpio_v2_line_event.timestamp_ns is CLOCK_MONOTONIC unless
// GPIO_V2_LINE_FLAG_EVENT_CLOCK_REALTIME is set, which this driver never sets); the simulator's
// sensor endpoint runs on the same host and stamps with the same clock. A double keeps nanosecond
// resolution up to 2^53 ns (about 104 days of uptime).

#include <cstdint>

namespace fidseek::drivers {

enum class EdgeKind : std::uint8_t {
  kFired = 1,    // rising edge: the beam starts being reflected
  kCleared = 2,  // falling edge: the beam stops being reflected
};

struct SensorEdge {
  EdgeKind kind = EdgeKind::kFired;
  // Seconds on CLOCK_MONOTONIC (see above).
  double time_s = 0.0;
  // Per-line sequence number, 1 for the first edge the source has seen since it (re)connected;
  // a gap between two consecutive edges means the source lost edges in between.
  std::uint32_t sequence = 0;
};

// The line is active after an edge of this kind.
[[nodiscard]] constexpr bool active_after(EdgeKind kind) { return kind == EdgeKind::kFired; }

// Device time (integer nanoseconds) to SI seconds, and back. The only place these units meet.
[[nodiscard]] constexpr double seconds_from_nanoseconds(std::uint64_t nanoseconds) {
  // Division, not * 1e-9: 1e9 is exact in binary, so whole and half seconds come out exact.
  return static_cast<double>(nanoseconds) / 1e9;
}
[[nodiscard]] constexpr std::uint64_t nanoseconds_from_seconds(double seconds) {
  // Positive only (guarded), so + 0.5 then truncation rounds half up; std::llround is not
  // constexpr in C++17.
  // NOLINTNEXTLINE(bugprone-incorrect-roundings)
  return seconds <= 0.0 ? 0U : static_cast<std::uint64_t>(seconds * 1e9 + 0.5);
}

}  // namespace fidseek::drivers
