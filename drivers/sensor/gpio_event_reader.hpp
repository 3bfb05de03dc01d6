#pragma once
// Reads edge events from a GPIO v2 line-request descriptor (the fd that GPIO_V2_GET_LINE_IOCTL
// returns, set O_NONBLOCK) and turns them into SensorEdges. Takes any descriptor that yields
// struct gpio_v2_line_event records, so it is tested with a pipe where there is no GPIO chip.

#include <linux/gpio.h>

#include <cstddef>

#include "drivers/sensor/sensor_edge.hpp"

namespace fidseek::drivers {

// Events read per read(2); the kernel hands out whole events only.
inline constexpr std::size_t kLineEventBatch = 16;

// One kernel event as an edge: GPIO_V2_LINE_EVENT_RISING_EDGE -> kFired, FALLING_EDGE ->
// kCleared, timestamp_ns (CLOCK_MONOTONIC) -> seconds, line_seqno -> sequence. False (and *edge
// untouched) for any other event id.
[[nodiscard]] bool edge_from_line_event(const gpio_v2_line_event& event, SensorEdge* edge);

struct LineEventRead {
  // Edges written to the output, oldest first.
  std::size_t count = 0;
  // The output filled up while events were still waiting.
  bool more_pending = false;
  // Events with an id that is no edge: skipped, and counted here so the caller reports them.
  std::size_t unknown_events = 0;
  // 0, or the errno of the failed read. End of file and a partial record, which a line fd never
  // gives while its chip exists, are reported as ENODEV and EPROTO.
  int error = 0;
};

// Reads what is available without blocking, at most `capacity` edges.
[[nodiscard]] LineEventRead read_line_events(int fd, SensorEdge* out, std::size_t capacity);

}  // namespace fidseek::drivers
