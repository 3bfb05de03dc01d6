// The firmware's socket input against the simulator's sensor endpoint over a real Unix socket:
// edges in order with their timestamps, lost edges while disconnected, a server that goes away
// and comes back, the stuck bound, and an allocation-free poll with edges flowing.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "drivers/sensor/socket_edge_source.hpp"
#include "simulation/emulators/sensor/sensor_line_server.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::drivers::EdgeKind;
using fidseek::drivers::SensorEdge;
using fidseek::drivers::SensorHealth;
using fidseek::drivers::SensorPoll;
using fidseek::drivers::SocketEdgeSource;
using fidseek::drivers::SocketSensorConfig;
using fidseek::sim::SensorLineServer;
using Sent = fidseek::sim::SensorLineServer::Sent;

namespace {

std::string temp_socket(const char* name) {
  return "/tmp/fidseek-sensor-rt-" + std::to_string(::getpid()) + "-" + name + ".sock";
}

bool contains(const char* text, const std::string& part) {
  return std::string(text).find(part) != std::string::npos;
}

SocketSensorConfig config_for(const std::string& path) {
  SocketSensorConfig config;
  config.socket_path = path;
  config.stuck_after_s = 2.0;
  config.retry_interval_s = 0.5;
  return config;
}

constexpr std::uint64_t kSecond = 1000000000ULL;

}  // namespace

SCENARIO("edges sent by the sensor endpoint arrive in order with their timestamps",
         "[sensor][socket][emulator]") {
  GIVEN("the endpoint and a connected firmware input") {
    const std::string path = temp_socket("order");
    SensorLineServer server(path);
    SocketEdgeSource source(config_for(path));
    REQUIRE(source.start(10.0));
    REQUIRE(server.service(10 * kSecond));
    REQUIRE(server.has_client());
    std::array<SensorEdge, 16> edges{};
    const SensorPoll hello = source.poll(edges.data(), edges.size(), 10.0);
    REQUIRE(hello.health == SensorHealth::kOk);
    CHECK_FALSE(hello.active);
    WHEN("the beam fires at 10.25 s, stops at 10.5 s, fires at 11 s") {
      CHECK(server.set_fired(true, 10 * kSecond + 250000000ULL) == Sent::kSent);
      CHECK(server.set_fired(true, 10 * kSecond + 300000000ULL) == Sent::kUnchanged);
      CHECK(server.set_fired(false, 10 * kSecond + 500000000ULL) == Sent::kSent);
      CHECK(server.set_fired(true, 11 * kSecond) == Sent::kSent);
      const SensorPoll poll = source.poll(edges.data(), edges.size(), 11.1);
      THEN("three edges numbered 1, 2, 3 arrive with exactly those times") {
        REQUIRE(poll.count == 3U);
        CHECK(edges[0].kind == EdgeKind::kFired);
        CHECK(edges[0].time_s == 10.25);
        CHECK(edges[0].sequence == 1U);
        CHECK(edges[1].kind == EdgeKind::kCleared);
        CHECK(edges[1].time_s == 10.5);
        CHECK(edges[1].sequence == 2U);
        CHECK(edges[2].kind == EdgeKind::kFired);
        CHECK(edges[2].time_s == 11.0);
        CHECK(edges[2].sequence == 3U);
        CHECK(poll.fired());
        CHECK(source.lost_edges() == 0U);
      }
      AND_WHEN("the beam stays on until 13.5 s (2.5 s > the 2 s bound)") {
        const SensorPoll later = source.poll(edges.data(), edges.size(), 13.5);
        THEN("the input reports a stuck sensor, not a hit") {
          CHECK(later.health == SensorHealth::kStuck);
          CHECK_FALSE(later.fired());
        }
        AND_WHEN("the beam stops at 13.6 s") {
          CHECK(server.set_fired(false, 13 * kSecond + 600000000ULL) == Sent::kSent);
          const SensorPoll cleared = source.poll(edges.data(), edges.size(), 13.7);
          THEN("the falling edge arrives and the input is healthy again") {
            REQUIRE(cleared.count == 1U);
            CHECK(cleared.health == SensorHealth::kOk);
            CHECK_FALSE(cleared.active);
            CHECK(source.message()[0] == '\0');
          }
        }
      }
    }
  }
}

SCENARIO("a connection that starts while the beam is on reports the level at once",
         "[sensor][socket][emulator]") {
  const std::string path = temp_socket("initial");
  SensorLineServer server(path, true);
  SocketEdgeSource source(config_for(path));
  REQUIRE(source.start(1.0));
  REQUIRE(server.service(1 * kSecond));
  std::array<SensorEdge, 4> edges{};
  const SensorPoll poll = source.poll(edges.data(), edges.size(), 1.0);
  CHECK(poll.count == 0U);
  CHECK(poll.active);
  CHECK(poll.health == SensorHealth::kOk);
}

SCENARIO("a dropped server is reported clearly and the input reconnects",
         "[sensor][socket][emulator]") {
  GIVEN("a connected input that has seen edge 1") {
    const std::string path = temp_socket("drop");
    auto server = std::make_unique<SensorLineServer>(path);
    SocketEdgeSource source(config_for(path));
    REQUIRE(source.start(0.0));
    REQUIRE(server->service(0));
    std::array<SensorEdge, 8> edges{};
    REQUIRE(server->set_fired(true, 1 * kSecond) == Sent::kSent);
    REQUIRE(source.poll(edges.data(), edges.size(), 1.0).count == 1U);
    WHEN("the server goes away") {
      server.reset();
      const SensorPoll lost = source.poll(edges.data(), edges.size(), 2.0);
      THEN("the input is disconnected, with no level, and says the server closed") {
        CHECK(lost.health == SensorHealth::kDisconnected);
        CHECK_FALSE(lost.active);
        CHECK_FALSE(lost.fired());
        INFO(source.message());
        CHECK(contains(source.message(), path));
        CHECK(contains(source.message(), "connection lost"));
        CHECK(contains(source.message(), "the server closed the connection"));
      }
      AND_WHEN("it polls while the server is still away") {
        (void)source.poll(edges.data(), edges.size(), 2.0);
        const SensorPoll retry = source.poll(edges.data(), edges.size(), 2.1);
        THEN("the message keeps the reason and adds the failed reconnect") {
          CHECK(retry.health == SensorHealth::kDisconnected);
          INFO(source.message());
          CHECK(contains(source.message(), "the server closed the connection"));
          CHECK(contains(source.message(), "reconnect failed"));
        }
      }
      AND_WHEN("a new server comes up on the same path") {
        (void)source.poll(edges.data(), edges.size(), 2.0);  // first reconnect attempt fails
        server = std::make_unique<SensorLineServer>(path);
        const SensorPoll early = source.poll(edges.data(), edges.size(), 2.2);
        THEN("the input waits for its retry interval (0.5 s) before trying again") {
          CHECK(early.health == SensorHealth::kDisconnected);
          CHECK_FALSE(source.connected());
        }
        (void)source.poll(edges.data(), edges.size(), 2.6);
        REQUIRE(source.connected());
        REQUIRE(server->service(2 * kSecond + 600000000ULL));
        const SensorPoll back = source.poll(edges.data(), edges.size(), 2.7);
        THEN("it is back, healthy, counted as a reconnect, and numbering starts afresh") {
          CHECK(back.health == SensorHealth::kOk);
          CHECK(source.reconnects() == 1U);
          CHECK(source.message()[0] == '\0');
          REQUIRE(server->set_fired(true, 3 * kSecond) == Sent::kSent);
          const SensorPoll next = source.poll(edges.data(), edges.size(), 3.1);
          REQUIRE(next.count == 1U);
          CHECK(edges[0].sequence == 1U);
          CHECK(edges[0].time_s == 3.0);
          CHECK(source.lost_edges() == 0U);
        }
      }
    }
  }
}

SCENARIO("edges the world makes while the firmware is away show up as lost",
         "[sensor][socket][emulator]") {
  const std::string path = temp_socket("gap");
  SensorLineServer server(path);
  SocketEdgeSource source(config_for(path));
  REQUIRE(source.start(0.0));
  REQUIRE(server.service(0));
  std::array<SensorEdge, 8> edges{};
  REQUIRE(source.poll(edges.data(), edges.size(), 0.0).health == SensorHealth::kOk);
  server.drop_client();
  const SensorPoll dropped = source.poll(edges.data(), edges.size(), 0.1);
  CHECK(dropped.health == SensorHealth::kDisconnected);
  // Edges 1 and 2 happen with nobody connected.
  CHECK(server.set_fired(true, kSecond) == Sent::kNoClient);
  CHECK(server.set_fired(false, 2 * kSecond) == Sent::kNoClient);
  // The source reconnects at once after a drop; the server sends the state (last edge = 2).
  (void)source.poll(edges.data(), edges.size(), 0.2);
  REQUIRE(source.connected());
  REQUIRE(server.service(3 * kSecond));
  CHECK(server.set_fired(true, 4 * kSecond) == Sent::kSent);
  const SensorPoll poll = source.poll(edges.data(), edges.size(), 4.1);
  REQUIRE(poll.count == 1U);
  THEN("the new edge is number 3 and nothing is counted lost: the state record carried 2") {
    CHECK(edges[0].sequence == 3U);
    CHECK(source.lost_edges() == 0U);
  }
}

SCENARIO("the endpoint notices a firmware that hung up", "[sensor][socket][emulator]") {
  const std::string path = temp_socket("hangup");
  SensorLineServer server(path);
  {
    SocketEdgeSource source(config_for(path));
    REQUIRE(source.start(0.0));
    REQUIRE(server.service(0));
    REQUIRE(server.has_client());
  }
  CHECK_FALSE(server.service(0));
  CHECK_FALSE(server.has_client());
  CHECK(server.set_fired(true, kSecond) == Sent::kNoClient);
}

SCENARIO("polling with edges flowing from the endpoint does not allocate",
         "[sensor][socket][emulator][allocation]") {
  const std::string path = temp_socket("alloc");
  SensorLineServer server(path);
  SocketEdgeSource source(config_for(path));
  REQUIRE(source.start(0.0));
  REQUIRE(server.service(0));
  std::array<SensorEdge, 4> edges{};
  std::size_t received = 0;
  bool all_sent = true;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    for (std::uint64_t i = 1; i <= 100; ++i) {
      all_sent = all_sent && server.set_fired(i % 2 == 1, i * 1000000ULL) == Sent::kSent;
      received += source.poll(edges.data(), edges.size(), 0.001 * static_cast<double>(i)).count;
    }
  });
  CHECK(allocations == 0U);
  CHECK(all_sent);
  CHECK(received == 100U);
  CHECK(source.lost_edges() == 0U);
}
