#pragma once
// The simulator's stand-in for the sensor line: edges arrive over a Unix-domain socket
// (SOCK_SEQPACKET, one record per packet, format in sensor_wire_format.hpp) from the sensor
// endpoint of fidseek-sim. Same poll() as the GPIO input. The source connects without blocking,
// waits for the server's line-state record before it reports a level, and when the server goes
// away it says so and reconnects at its retry interval.

#include <sys/socket.h>
#include <sys/un.h>

#include <cstdint>
#include <string>

#include "drivers/sensor/edge_source.hpp"
#include "drivers/sensor/edge_tracker.hpp"
#include "drivers/sensor/status_text.hpp"

namespace fidseek::drivers {

struct SocketSensorConfig {
  std::string socket_path = "/tmp/fidseek-sim/sensor.sock";
  double stuck_after_s = kDefaultStuckAfterS;
  // How often poll() tries to connect while there is no connection.
  double retry_interval_s = 0.5;
};

class SocketEdgeSource final : public EdgeSource {
 public:
  // Throws std::invalid_argument when the path does not fit a sockaddr_un or a bound is bad.
  explicit SocketEdgeSource(const SocketSensorConfig& config);
  ~SocketEdgeSource() override;

  // One connection attempt; true when connected (the level follows with the server's state
  // record, so health stays kDisconnected until the first poll that receives it).
  [[nodiscard]] bool start(double now_s) override;
  [[nodiscard]] SensorPoll poll(SensorEdge* edges_out, std::size_t capacity, double now_s) override;
  [[nodiscard]] const char* message() const override { return status_.c_str(); }
  [[nodiscard]] std::uint64_t lost_edges() const override { return tracker_.lost_edges(); }

  [[nodiscard]] bool connected() const { return fd_ >= 0; }
  // Connections made after the first one.
  [[nodiscard]] std::uint64_t reconnects() const { return reconnects_; }
  [[nodiscard]] const char* socket_path() const { return address_.sun_path; }

 private:
  enum class Link : std::uint8_t { kDown, kAwaitingState, kUp };

  bool try_connect(double now_s);
  // Closes the connection because of `reason` and schedules an immediate reconnect attempt.
  void drop(const char* reason, int error_number, double now_s);
  void report_stuck_or_ok(double now_s);

  sockaddr_un address_{};
  int fd_ = -1;
  Link link_ = Link::kDown;
  EdgeTracker tracker_;
  StatusText status_;
  // Why the last connection ended ("" if none), kept for the messages of the reconnect attempts.
  char drop_reason_[96] = {};
  SensorHealth health_ = SensorHealth::kDisconnected;
  double retry_interval_s_;
  double next_retry_s_ = 0.0;
  std::uint64_t connections_ = 0;
  std::uint64_t reconnects_ = 0;
};

}  // namespace fidseek::drivers
