#pragma once
// A TCP endpoint in front of an emulator's pseudo-terminal, so hosts that look for a simulated
// robot on a socket (ARIA's ArRobotConnector tries TCP 127.0.0.1:8101 first, the MobileSim /
// AMRISim convention, reference/pioneer-arcos.md "TCP") reach the same emulated device as the
// pseudo-terminal's clients. One TCP client at a time: its bytes go to the device as if written
// on the line, the device's answers come back on the socket; a further client is accepted and
// closed at once while one is connected. A client that disconnects is like a host that stopped
// talking: the device's own rules apply (the ARCOS watchdog stops the base; the next host finds
// the session open and CLOSEs it). The pseudo-terminal and the socket share one line: use one
// or the other at a time.
//
// Runs on its own thread between start() and stop().

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace fidseek::sim {

inline constexpr int kMobileSimPort = 8101;

struct TcpLineBridgeStatus {
  std::uint64_t clients = 0;          // accepted and served
  std::uint64_t refused_clients = 0;  // arrived while one was connected
  std::uint64_t bytes_to_device = 0;
  std::uint64_t bytes_to_client = 0;
  std::string thread_error;  // why the thread stopped, if it did on an error
};

class TcpLineBridge {
 public:
  // Listens on address:port (throws std::system_error naming the address when it cannot, e.g.
  // the port is taken by another simulator). `line_path` is the pseudo-terminal's slave.
  TcpLineBridge(std::string line_path, const std::string& address = "127.0.0.1",
                int port = kMobileSimPort);
  ~TcpLineBridge();
  TcpLineBridge(const TcpLineBridge&) = delete;
  TcpLineBridge& operator=(const TcpLineBridge&) = delete;

  void start();
  void stop();

  [[nodiscard]] const std::string& endpoint() const { return endpoint_; }  // "127.0.0.1:8101"
  [[nodiscard]] TcpLineBridgeStatus status() const;

 private:
  void run();
  void serve_client(int client_fd);
  // Opens the line raw and forgets what the device sent before this client.
  [[nodiscard]] int open_line() const;

  std::string line_path_;
  std::string endpoint_;
  int listen_fd_ = -1;
  std::atomic<bool> running_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  TcpLineBridgeStatus status_;
};

}  // namespace fidseek::sim
