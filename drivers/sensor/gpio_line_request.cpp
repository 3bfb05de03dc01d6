#include "drivers/sensor/gpio_line_request.hpp"

#include <cstring>

namespace fidseek::drivers {

std::uint64_t sensor_line_flags(bool active_low) {
  std::uint64_t flags =
      GPIO_V2_LINE_FLAG_INPUT | GPIO_V2_LINE_FLAG_EDGE_RISING | GPIO_V2_LINE_FLAG_EDGE_FALLING;
  if (active_low) {
    flags |= GPIO_V2_LINE_FLAG_ACTIVE_LOW;
  }
  return flags;
}

LineRequestError build_line_request(const GpioLineSettings& settings,
                                    gpio_v2_line_request* request) {
  if (settings.consumer == nullptr || settings.consumer[0] == '\0') {
    return LineRequestError::kNoConsumer;
  }
  const std::size_t consumer_length = std::strlen(settings.consumer);
  if (consumer_length >= sizeof request->consumer) {
    return LineRequestError::kConsumerTooLong;
  }
  std::memset(request, 0, sizeof *request);
  request->offsets[0] = settings.offset;
  request->num_lines = 1;
  std::memcpy(request->consumer, settings.consumer, consumer_length);
  request->event_buffer_size = settings.event_buffer_size;
  request->config.flags = sensor_line_flags(settings.active_low);
  if (settings.debounce_us > 0) {
    // One attribute, applying to the request's line 0 (mask bit 0).
    gpio_v2_line_config_attribute& debounce = request->config.attrs[0];
    debounce.attr.id = GPIO_V2_LINE_ATTR_ID_DEBOUNCE;
    debounce.attr.debounce_period_us = settings.debounce_us;
    debounce.mask = 1U;
    request->config.num_attrs = 1;
  }
  request->fd = -1;
  return LineRequestError::kNone;
}

}  // namespace fidseek::drivers
