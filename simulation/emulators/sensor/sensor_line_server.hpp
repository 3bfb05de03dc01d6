#pragma once
// The simulator's sensor endpoint: the server side of the Unix-domain socket that the firmware's
// SocketEdgeSource connects to. It listens on a path, accepts the firmware's connection, sends
// the line state right after accepting, and sends an edge whenever the simulated world says the
// beam starts or stops firing. Records follow drivers/sensor/sensor_wire_format.hpp (the
// emulator shares that header, not the driver library). Single-threaded and non-blocking, so a
// test or the fidseek-sim loop drives it by calling service() and set_fired().

#include <cstdint>
#include <string>

namespace fidseek::sim {

class SensorLineServer {
 public:
  enum class Sent : std::uint8_t {
    kUnchanged,   // the level did not change: no edge
    kSent,        // edge sent to the connected client
    kNoClient,    // edge numbered but nobody connected (the client will see the gap)
    kClientLost,  // the send failed; the client was dropped
  };

  // Listens on `socket_path`, replacing a stale socket file there. Throws std::system_error
  // naming the call and the path.
  explicit SensorLineServer(std::string socket_path, bool initially_fired = false);
  // Closes every descriptor and removes the socket file.
  ~SensorLineServer();
  SensorLineServer(const SensorLineServer&) = delete;
  SensorLineServer& operator=(const SensorLineServer&) = delete;

  // Notices a client that hung up, then accepts a waiting connection (waiting up to timeout_ms
  // for one; 0 = do not wait), replacing any current client, and sends it the line state stamped
  // `now_ns`. True when a new client was accepted.
  bool service(std::uint64_t now_ns, int timeout_ms = 0);

  // The world's beam state at `timestamp_ns` (CLOCK_MONOTONIC of this host). A change of level is
  // an edge with the next sequence number.
  Sent set_fired(bool fired, std::uint64_t timestamp_ns);

  // Closes the current client's connection (a simulated cable pull).
  void drop_client();

  [[nodiscard]] bool has_client() const { return client_fd_ >= 0; }
  [[nodiscard]] bool fired() const { return fired_; }
  [[nodiscard]] std::uint32_t last_sequence() const { return sequence_; }
  [[nodiscard]] const std::string& path() const { return path_; }

  // Now on CLOCK_MONOTONIC in nanoseconds, the clock the firmware's timestamps use.
  [[nodiscard]] static std::uint64_t monotonic_now_ns();

 private:
  bool send_record(const std::uint8_t* bytes, std::size_t size);

  std::string path_;
  int listen_fd_ = -1;
  int client_fd_ = -1;
  bool fired_ = false;
  std::uint32_t sequence_ = 0;
};

}  // namespace fidseek::sim
