#include "drivers/sensor/gpio_edge_source.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "drivers/sensor/gpio_event_reader.hpp"
#include "drivers/sensor/gpio_line_request.hpp"

namespace fidseek::drivers {

GpioEdgeSource::GpioEdgeSource(const GpioSensorConfig& config)
    : tracker_(config.stuck_after_s), retry_interval_s_(config.retry_interval_s) {
  if (config.chip_path.empty() || config.chip_path.size() >= sizeof chip_path_) {
    throw std::invalid_argument("sensor gpio: chip path '" + config.chip_path +
                                "' is empty or longer than 127 characters");
  }
  if (!(config.retry_interval_s > 0.0)) {
    throw std::invalid_argument("sensor gpio: retry interval must be a positive duration");
  }
  std::memcpy(chip_path_, config.chip_path.c_str(), config.chip_path.size() + 1);
  GpioLineSettings settings;
  settings.offset = config.line_offset;
  settings.active_low = config.active_low;
  settings.debounce_us = config.debounce_us;
  settings.consumer = config.consumer.c_str();
  const LineRequestError error = build_line_request(settings, &request_);
  if (error != LineRequestError::kNone) {
    throw std::invalid_argument("sensor gpio " + config.chip_path + " line " +
                                std::to_string(config.line_offset) + ": consumer '" +
                                config.consumer + "': " + describe(error));
  }
  status_.set("gpio %s line %u: not started", chip_path_, request_.offsets[0]);
}

GpioEdgeSource::~GpioEdgeSource() { close_line(); }

void GpioEdgeSource::close_line() {
  if (line_fd_ >= 0) {
    ::close(line_fd_);
    line_fd_ = -1;
  }
}

void GpioEdgeSource::fail(const char* what, int error_number, double now_s) {
  close_line();
  health_ = SensorHealth::kFault;
  status_.set("gpio %s line %u: %s: %s", chip_path_, request_.offsets[0], what,
              std::strerror(error_number));
  next_retry_s_ = now_s + retry_interval_s_;
}

bool GpioEdgeSource::open_line(double now_s) {
  close_line();
  const int chip_fd = ::open(chip_path_, O_RDONLY | O_CLOEXEC);
  if (chip_fd < 0) {
    fail("cannot open the GPIO chip", errno, now_s);
    return false;
  }
  // The kernel writes the line fd into the request it is given; keep request_ as configured.
  gpio_v2_line_request request = request_;
  const int requested = ::ioctl(chip_fd, GPIO_V2_GET_LINE_IOCTL, &request);
  const int request_errno = errno;
  ::close(chip_fd);
  if (requested < 0) {
    fail("cannot request the line (GPIO_V2_GET_LINE_IOCTL)", request_errno, now_s);
    return false;
  }
  line_fd_ = request.fd;
  const int flags = ::fcntl(line_fd_, F_GETFL);
  if (flags < 0 || ::fcntl(line_fd_, F_SETFL, flags | O_NONBLOCK) < 0) {
    fail("cannot make the line descriptor non-blocking", errno, now_s);
    return false;
  }
  // Initial level, logical (the kernel applies active-low): bit 0 of the request's lines.
  gpio_v2_line_values values{};
  values.mask = 1U;
  if (::ioctl(line_fd_, GPIO_V2_LINE_GET_VALUES_IOCTL, &values) < 0) {
    fail("cannot read the line level (GPIO_V2_LINE_GET_VALUES_IOCTL)", errno, now_s);
    return false;
  }
  // A fresh request numbers its events from 1 again.
  tracker_.reset((values.bits & 1U) != 0, now_s, 0);
  health_ = SensorHealth::kOk;
  status_.clear();
  return true;
}

bool GpioEdgeSource::start(double now_s) { return open_line(now_s); }

SensorPoll GpioEdgeSource::poll(SensorEdge* edges_out, std::size_t capacity, double now_s) {
  SensorPoll result;
  if (line_fd_ < 0 && now_s >= next_retry_s_) {
    (void)open_line(now_s);
  }
  if (line_fd_ < 0) {
    result.health = SensorHealth::kFault;
    return result;
  }
  const LineEventRead read = read_line_events(line_fd_, edges_out, capacity);
  for (std::size_t i = 0; i < read.count; ++i) {
    // Gaps are counted in the tracker; the kernel drops the oldest events when its buffer is
    // full, so the newest edge, and with it the level, stays right.
    (void)tracker_.record(edges_out[i]);
  }
  unknown_events_ += read.unknown_events;
  result.count = read.count;
  result.more_pending = read.more_pending;
  if (read.error != 0) {
    fail("cannot read line events", read.error, now_s);
    result.health = SensorHealth::kFault;
    return result;
  }
  result.active = tracker_.active();
  if (tracker_.stuck(now_s)) {
    if (health_ != SensorHealth::kStuck) {
      status_.set("gpio %s line %u: active for more than %.3f s without a break: sensor stuck on?",
                  chip_path_, request_.offsets[0], tracker_.stuck_after_s());
    }
    health_ = SensorHealth::kStuck;
  } else {
    health_ = SensorHealth::kOk;
    status_.clear();
  }
  result.health = health_;
  return result;
}

}  // namespace fidseek::drivers
