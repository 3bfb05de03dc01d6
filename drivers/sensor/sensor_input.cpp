#include "drivers/sensor/sensor_input.hpp"

namespace fidseek::drivers {

std::optional<SensorInputKind> parse_sensor_input_kind(std::string_view text) {
  if (text == "gpio") {
    return SensorInputKind::kGpio;
  }
  if (text == "socket") {
    return SensorInputKind::kSocket;
  }
  return std::nullopt;
}

SensorInput::SensorInput(const SensorInputConfig& config) : kind_(config.kind) {
  if (kind_ == SensorInputKind::kGpio) {
    gpio_.emplace(config.gpio);
  } else {
    socket_.emplace(config.socket);
  }
}

EdgeSource& SensorInput::source() {
  if (gpio_) {
    return *gpio_;
  }
  return *socket_;
}

}  // namespace fidseek::drivers
