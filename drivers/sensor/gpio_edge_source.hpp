#pragma once
// The photoelectric sensor on a GPIO line of the onboard computer, through the Linux GPIO
// character device (v2 uAPI, linux/gpio.h): the line is requested as an input with edge
// detection on both edges, the kernel timestamps each edge on CLOCK_MONOTONIC and numbers it, and
// poll() reads the queued events without blocking. No libgpiod: the kernel header is enough.

#include <linux/gpio.h>

#include <cstdint>
#include <string>

#include "drivers/sensor/edge_source.hpp"
#include "drivers/sensor/edge_tracker.hpp"
#include "drivers/sensor/status_text.hpp"

namespace fidseek::drivers {

struct GpioSensorConfig {
  std::string chip_path = "/dev/gpiochip0";
  std::uint32_t line_offset = 0;
  // True when the sensor output pulls the line low while the beam is reflected.
  bool active_low = false;
  // Kernel debounce in microseconds (0 = none). A transistor output does not bounce; a relay
  // output wants a few milliseconds. Debounce delays every edge by this much.
  std::uint32_t debounce_us = 0;
  std::string consumer = "fidseek-sensor";
  double stuck_after_s = kDefaultStuckAfterS;
  // How often poll() tries to reopen the line after a fault.
  double retry_interval_s = 1.0;
};

class GpioEdgeSource final : public EdgeSource {
 public:
  // Validates the configuration (path length, consumer label, bounds) and builds the line
  // request; throws std::invalid_argument naming the bad field. Opens nothing: see start().
  explicit GpioEdgeSource(const GpioSensorConfig& config);
  ~GpioEdgeSource() override;

  [[nodiscard]] bool start(double now_s) override;
  [[nodiscard]] SensorPoll poll(SensorEdge* edges_out, std::size_t capacity, double now_s) override;
  [[nodiscard]] const char* message() const override { return status_.c_str(); }
  [[nodiscard]] std::uint64_t lost_edges() const override { return tracker_.lost_edges(); }

  [[nodiscard]] bool is_open() const { return line_fd_ >= 0; }
  [[nodiscard]] const char* chip_path() const { return chip_path_; }
  [[nodiscard]] std::uint32_t line_offset() const { return request_.offsets[0]; }
  // The request handed to the kernel (for diagnostics and tests).
  [[nodiscard]] const gpio_v2_line_request& request() const { return request_; }
  // Kernel events that were no edge (skipped).
  [[nodiscard]] std::uint64_t unknown_events() const { return unknown_events_; }

 private:
  bool open_line(double now_s);
  void close_line();
  void fail(const char* what, int error_number, double now_s);

  char chip_path_[128] = {};
  gpio_v2_line_request request_{};
  int line_fd_ = -1;
  EdgeTracker tracker_;
  StatusText status_;
  SensorHealth health_ = SensorHealth::kFault;
  double retry_interval_s_;
  double next_retry_s_ = 0.0;
  std::uint64_t unknown_events_ = 0;
};

}  // namespace fidseek::drivers
