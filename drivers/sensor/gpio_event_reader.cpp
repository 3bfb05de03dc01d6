#include "drivers/sensor/gpio_event_reader.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>

namespace fidseek::drivers {

bool edge_from_line_event(const gpio_v2_line_event& event, SensorEdge* edge) {
  if (event.id == GPIO_V2_LINE_EVENT_RISING_EDGE) {
    edge->kind = EdgeKind::kFired;
  } else if (event.id == GPIO_V2_LINE_EVENT_FALLING_EDGE) {
    edge->kind = EdgeKind::kCleared;
  } else {
    return false;
  }
  edge->time_s = seconds_from_nanoseconds(event.timestamp_ns);
  edge->sequence = event.line_seqno;
  return true;
}

namespace {

bool readable_now(int fd) {
  pollfd pfd{fd, POLLIN, 0};
  return ::poll(&pfd, 1, 0) > 0 && (pfd.revents & POLLIN) != 0;
}

}  // namespace

LineEventRead read_line_events(int fd, SensorEdge* out, std::size_t capacity) {
  LineEventRead result;
  std::array<gpio_v2_line_event, kLineEventBatch> events{};
  while (result.count < capacity) {
    const std::size_t wanted = std::min(kLineEventBatch, capacity - result.count);
    const ssize_t got = ::read(fd, events.data(), wanted * sizeof(gpio_v2_line_event));
    if (got < 0) {
      if (errno == EINTR) {
        continue;
      }
      if (errno != EAGAIN && errno != EWOULDBLOCK) {
        result.error = errno;
      }
      return result;
    }
    if (got == 0) {
      result.error = ENODEV;
      return result;
    }
    const auto bytes = static_cast<std::size_t>(got);
    if (bytes % sizeof(gpio_v2_line_event) != 0) {
      result.error = EPROTO;
    }
    const std::size_t whole = bytes / sizeof(gpio_v2_line_event);
    for (std::size_t i = 0; i < whole; ++i) {
      if (edge_from_line_event(events[i], &out[result.count])) {
        ++result.count;
      } else {
        ++result.unknown_events;
      }
    }
    if (result.error != 0 || whole < wanted) {
      // Drained (or broken): the kernel returns fewer events only when no more are queued.
      return result;
    }
  }
  result.more_pending = readable_now(fd);
  return result;
}

}  // namespace fidseek::drivers
