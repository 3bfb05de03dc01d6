// The socket input against a bare listening socket that the test drives with hand-written record
// bytes (no emulator), so the client is checked against the documented format itself.

#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "drivers/sensor/sensor_input.hpp"
#include "drivers/sensor/socket_edge_source.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::drivers::EdgeKind;
using fidseek::drivers::SensorEdge;
using fidseek::drivers::SensorHealth;
using fidseek::drivers::SensorPoll;
using fidseek::drivers::SocketEdgeSource;
using fidseek::drivers::SocketSensorConfig;

namespace {

using Bytes = std::array<std::uint8_t, 16>;

// Line state, inactive, no edges yet, sampled at 1 s (0x3B9ACA00 ns).
constexpr Bytes kStateInactive = {0x53, 0x01, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00,
                                  0x00, 0xCA, 0x9A, 0x3B, 0x00, 0x00, 0x00, 0x00};
// Fired edge 1 at 1.5 s (0x59682F00 ns).
constexpr Bytes kFired1 = {0x53, 0x01, 0x01, 0x01, 0x01, 0x00, 0x00, 0x00,
                           0x00, 0x2F, 0x68, 0x59, 0x00, 0x00, 0x00, 0x00};
// Cleared edge 2 at 2 s (0x77359400 ns).
constexpr Bytes kCleared2 = {0x53, 0x01, 0x02, 0x00, 0x02, 0x00, 0x00, 0x00,
                             0x00, 0x94, 0x35, 0x77, 0x00, 0x00, 0x00, 0x00};
// Fired edge 5 at 3 s (0xB2D05E00 ns): edges 3 and 4 missing.
constexpr Bytes kFired5 = {0x53, 0x01, 0x01, 0x01, 0x05, 0x00, 0x00, 0x00,
                           0x00, 0x5E, 0xD0, 0xB2, 0x00, 0x00, 0x00, 0x00};

std::string temp_socket(const char* name) {
  return "/tmp/fidseek-sensor-" + std::to_string(::getpid()) + "-" + name + ".sock";
}

bool contains(const char* text, const std::string& part) {
  return std::string(text).find(part) != std::string::npos;
}

// A listening SOCK_SEQPACKET socket and at most one accepted peer, driven by the test.
class BareServer {
 public:
  explicit BareServer(std::string path) : path_(std::move(path)) {
    ::unlink(path_.c_str());
    listen_fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    REQUIRE(listen_fd_ >= 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path_.c_str(), sizeof address.sun_path - 1);
    REQUIRE(::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0);
    REQUIRE(::listen(listen_fd_, 2) == 0);
  }
  ~BareServer() {
    if (peer_fd_ >= 0) {
      ::close(peer_fd_);
    }
    ::close(listen_fd_);
    ::unlink(path_.c_str());
  }
  BareServer(const BareServer&) = delete;
  BareServer& operator=(const BareServer&) = delete;

  // The client has connected already (a Unix connect completes into the backlog).
  void accept_peer() {
    peer_fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    REQUIRE(peer_fd_ >= 0);
  }
  void send(const std::uint8_t* data, std::size_t size) {
    REQUIRE(::send(peer_fd_, data, size, MSG_NOSIGNAL) == static_cast<ssize_t>(size));
  }
  void send(const Bytes& bytes) { send(bytes.data(), bytes.size()); }

 private:
  std::string path_;
  int listen_fd_ = -1;
  int peer_fd_ = -1;
};

SocketSensorConfig config_for(const std::string& path) {
  SocketSensorConfig config;
  config.socket_path = path;
  config.stuck_after_s = 2.0;
  config.retry_interval_s = 0.5;
  return config;
}

}  // namespace

SCENARIO("with no server the socket input says where it looked and keeps trying",
         "[sensor][socket]") {
  const std::string path = temp_socket("absent");
  ::unlink(path.c_str());
  SocketEdgeSource source(config_for(path));
  CHECK_FALSE(source.start(0.0));
  INFO(source.message());
  CHECK(contains(source.message(), path));
  CHECK(contains(source.message(), "No such file or directory"));
  CHECK(contains(source.message(), "retrying every 0.5 s"));
  std::array<SensorEdge, 4> edges{};
  const SensorPoll poll = source.poll(edges.data(), edges.size(), 0.1);
  CHECK(poll.health == SensorHealth::kDisconnected);
  CHECK_FALSE(poll.active);
}

SCENARIO("the socket input decodes hand-written records from the server", "[sensor][socket]") {
  GIVEN("a connected source and a server that sent the line state") {
    const std::string path = temp_socket("bare");
    BareServer server(path);
    SocketEdgeSource source(config_for(path));
    REQUIRE(source.start(0.0));
    server.accept_peer();
    std::array<SensorEdge, 8> edges{};
    WHEN("nothing has been sent yet") {
      const SensorPoll poll = source.poll(edges.data(), edges.size(), 0.5);
      THEN("the level is unknown: disconnected, waiting for the state") {
        CHECK(poll.health == SensorHealth::kDisconnected);
        CHECK(contains(source.message(), "waiting for the line state"));
      }
    }
    server.send(kStateInactive);
    WHEN("it sends fired 1, cleared 2, then fired 5") {
      server.send(kFired1);
      server.send(kCleared2);
      server.send(kFired5);
      const SensorPoll poll = source.poll(edges.data(), edges.size(), 3.1);
      THEN("three edges arrive in order with their times, and two are reported lost") {
        REQUIRE(poll.count == 3U);
        CHECK(poll.health == SensorHealth::kOk);
        CHECK(edges[0].kind == EdgeKind::kFired);
        CHECK(edges[0].time_s == 1.5);
        CHECK(edges[0].sequence == 1U);
        CHECK(edges[1].kind == EdgeKind::kCleared);
        CHECK(edges[1].time_s == 2.0);
        CHECK(edges[2].kind == EdgeKind::kFired);
        CHECK(edges[2].time_s == 3.0);
        CHECK(edges[2].sequence == 5U);
        CHECK(source.lost_edges() == 2U);
        CHECK(poll.active);
        CHECK(poll.fired());
      }
      AND_WHEN("the line stays active past the 2 s bound (fired at 3 s, now 5.5 s)") {
        const SensorPoll later = source.poll(edges.data(), edges.size(), 5.5);
        THEN("it is stuck: active, but not fired") {
          CHECK(later.health == SensorHealth::kStuck);
          CHECK(later.active);
          CHECK_FALSE(later.fired());
          CHECK(contains(source.message(), "stuck"));
          CHECK(contains(source.message(), path));
        }
      }
    }
    WHEN("it sends three edges and the caller has room for two") {
      server.send(kFired1);
      server.send(kCleared2);
      server.send(kFired5);
      const SensorPoll first = source.poll(edges.data(), 2, 3.1);
      const SensorPoll second = source.poll(edges.data(), 2, 3.1);
      THEN("two come first with more pending, the third next") {
        CHECK(first.count == 2U);
        CHECK(first.more_pending);
        REQUIRE(second.count == 1U);
        CHECK_FALSE(second.more_pending);
        CHECK(edges[0].sequence == 5U);
      }
    }
    WHEN("it sends a record with a wrong magic byte") {
      Bytes bad = kFired1;
      bad[0] = 0x00;
      server.send(bad);
      const SensorPoll poll = source.poll(edges.data(), edges.size(), 1.0);
      THEN("the source drops the connection and says why") {
        CHECK(poll.health == SensorHealth::kDisconnected);
        CHECK_FALSE(source.connected());
        CHECK(contains(source.message(), "bad magic"));
      }
    }
    WHEN("it sends a 17-byte packet") {
      std::array<std::uint8_t, 17> longer{};
      std::memcpy(longer.data(), kFired1.data(), kFired1.size());
      server.send(longer.data(), longer.size());
      (void)source.poll(edges.data(), edges.size(), 1.0);
      THEN("the size is the complaint") { CHECK(contains(source.message(), "not 16 bytes")); }
    }
  }
  GIVEN("a server that sends an edge before the line state") {
    const std::string path = temp_socket("early");
    BareServer server(path);
    SocketEdgeSource source(config_for(path));
    REQUIRE(source.start(0.0));
    server.accept_peer();
    server.send(kFired1);
    std::array<SensorEdge, 4> edges{};
    const SensorPoll poll = source.poll(edges.data(), edges.size(), 1.0);
    THEN("the edge is refused as a protocol error") {
      CHECK(poll.count == 0U);
      CHECK(contains(source.message(), "before the line state"));
    }
  }
}

SCENARIO("polling the socket input does not allocate", "[sensor][socket][allocation]") {
  const std::string path = temp_socket("alloc");
  BareServer server(path);
  SocketEdgeSource source(config_for(path));
  REQUIRE(source.start(0.0));
  server.accept_peer();
  server.send(kStateInactive);
  server.send(kFired1);
  server.send(kCleared2);
  std::array<SensorEdge, 8> edges{};
  SensorPoll poll;
  const std::size_t allocations = fidseek::test::count_allocations(
      [&] { poll = source.poll(edges.data(), edges.size(), 2.5); });
  CHECK(allocations == 0U);
  CHECK(poll.count == 2U);
  WHEN("the server is gone and the source keeps reconnecting") {
    const std::string gone = temp_socket("alloc-absent");
    ::unlink(gone.c_str());
    SocketEdgeSource orphan(config_for(gone));
    (void)orphan.start(0.0);
    const std::size_t retry_allocations = fidseek::test::count_allocations([&] {
      for (int i = 1; i <= 10; ++i) {
        poll = orphan.poll(edges.data(), edges.size(), 0.5 * i);
      }
    });
    THEN("that does not allocate either") {
      CHECK(retry_allocations == 0U);
      CHECK(poll.health == SensorHealth::kDisconnected);
    }
  }
}

SCENARIO("the configuration chooses the sensor input", "[sensor][config]") {
  using fidseek::drivers::parse_sensor_input_kind;
  using fidseek::drivers::SensorInput;
  using fidseek::drivers::SensorInputConfig;
  using fidseek::drivers::SensorInputKind;
  CHECK(parse_sensor_input_kind("gpio") == SensorInputKind::kGpio);
  CHECK(parse_sensor_input_kind("socket") == SensorInputKind::kSocket);
  CHECK_FALSE(parse_sensor_input_kind("GPIO").has_value());
  CHECK_FALSE(parse_sensor_input_kind("").has_value());
  GIVEN("a socket configuration pointing nowhere") {
    SensorInputConfig config;
    config.kind = SensorInputKind::kSocket;
    config.socket.socket_path = temp_socket("chosen");
    ::unlink(config.socket.socket_path.c_str());
    SensorInput input(config);
    THEN("the source is the socket input") {
      CHECK(input.kind() == SensorInputKind::kSocket);
      CHECK_FALSE(input.source().start(0.0));
      CHECK(contains(input.source().message(), "sensor socket"));
    }
  }
  GIVEN("a GPIO configuration pointing at a missing chip") {
    SensorInputConfig config;
    config.gpio.chip_path = "/dev/gpiochip-fidseek-missing";
    SensorInput input(config);
    THEN("the source is the GPIO input") {
      CHECK(input.kind() == SensorInputKind::kGpio);
      CHECK_FALSE(input.source().start(0.0));
      CHECK(contains(input.source().message(), "gpio /dev/gpiochip-fidseek-missing"));
    }
  }
  THEN("a socket path longer than a sockaddr_un holds is refused") {
    SocketSensorConfig config;
    config.socket_path = "/tmp/" + std::string(120, 'a');
    CHECK_THROWS_AS(SocketEdgeSource(config), std::invalid_argument);
  }
}
