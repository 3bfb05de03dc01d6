#pragma once
// The sensor input the configuration chose: the GPIO line on the robot or the simulator's socket.
// The firmware builds one at start-up and polls source() from the control loop.

#include <optional>
#include <string_view>

#include "drivers/sensor/edge_source.hpp"
#include "drivers/sensor/gpio_edge_source.hpp"
#include "drivers/sensor/socket_edge_source.hpp"

namespace fidseek::drivers {

enum class SensorInputKind : std::uint8_t {
  kGpio,    // "gpio": Linux GPIO character device
  kSocket,  // "socket": Unix-domain socket to fidseek-sim
};

// "gpio" or "socket" (the configuration file's spelling); nullopt for anything else.
[[nodiscard]] std::optional<SensorInputKind> parse_sensor_input_kind(std::string_view text);

struct SensorInputConfig {
  SensorInputKind kind = SensorInputKind::kGpio;
  GpioSensorConfig gpio;
  SocketSensorConfig socket;
};

class SensorInput {
 public:
  // Builds the chosen source (throws std::invalid_argument on a bad configuration).
  explicit SensorInput(const SensorInputConfig& config);
  SensorInput(const SensorInput&) = delete;
  SensorInput& operator=(const SensorInput&) = delete;

  [[nodiscard]] SensorInputKind kind() const { return kind_; }
  [[nodiscard]] EdgeSource& source();

 private:
  SensorInputKind kind_;
  std::optional<GpioEdgeSource> gpio_;
  std::optional<SocketEdgeSource> socket_;
};

}  // namespace fidseek::drivers
