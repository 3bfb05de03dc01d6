#pragma once
// Builds the Linux GPIO v2 line request (linux/gpio.h, GPIO_V2_GET_LINE_IOCTL) for the sensor:
// one input line with edge detection on both edges, optional active-low inversion and optional
// kernel debounce. Pure: no I/O, so the request is tested without a GPIO chip.

#include <linux/gpio.h>

#include <cstdint>

namespace fidseek::drivers {

struct GpioLineSettings {
  std::uint32_t offset = 0;
  // The sensor output pulls the line low when the beam is reflected (NPN/open-collector
  // outputs do): the kernel then reports active = physical low.
  bool active_low = false;
  // Kernel debounce period in microseconds; 0 = no debounce attribute.
  std::uint32_t debounce_us = 0;
  // Consumer label shown by gpioinfo; at most GPIO_MAX_NAME_SIZE - 1 (31) characters.
  const char* consumer = "fidseek-sensor";
  // Suggested kernel event buffer (0 = kernel default of 16 per line).
  std::uint32_t event_buffer_size = 0;
};

enum class LineRequestError : std::uint8_t {
  kNone,
  kConsumerTooLong,
  kNoConsumer,
};

[[nodiscard]] constexpr const char* describe(LineRequestError error) {
  switch (error) {
    case LineRequestError::kNone:
      return "ok";
    case LineRequestError::kConsumerTooLong:
      return "consumer label longer than 31 characters";
    case LineRequestError::kNoConsumer:
      return "no consumer label";
  }
  return "unknown line request error";
}

// The line flags the sensor asks for: GPIO_V2_LINE_FLAG_INPUT | EDGE_RISING | EDGE_FALLING,
// plus ACTIVE_LOW if requested. Timestamps stay on CLOCK_MONOTONIC (no EVENT_CLOCK_* flag).
[[nodiscard]] std::uint64_t sensor_line_flags(bool active_low);

// Fills *request (zeroing everything else, as the uAPI requires of padding) or reports why not.
[[nodiscard]] LineRequestError build_line_request(const GpioLineSettings& settings,
                                                  gpio_v2_line_request* request);

}  // namespace fidseek::drivers
