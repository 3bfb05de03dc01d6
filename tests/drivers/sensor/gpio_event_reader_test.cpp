// Reading kernel line events, with a pipe standing in for the line-request descriptor: the test
// writes struct gpio_v2_line_event records laid out by hand (linux/gpio.h: u64 timestamp_ns at
// 0, u32 id at 8, offset at 12, seqno at 16, line_seqno at 20, 24 bytes of padding; 48 bytes).

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "drivers/sensor/gpio_event_reader.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::drivers::EdgeKind;
using fidseek::drivers::LineEventRead;
using fidseek::drivers::read_line_events;
using fidseek::drivers::SensorEdge;

namespace {

using EventBytes = std::array<std::uint8_t, 48>;

void put_le(EventBytes& bytes, std::size_t at, std::uint64_t value, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    bytes[at + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

EventBytes event_bytes(std::uint64_t timestamp_ns, std::uint32_t id, std::uint32_t line_seqno) {
  EventBytes bytes{};
  put_le(bytes, 0, timestamp_ns, 8);
  put_le(bytes, 8, id, 4);
  put_le(bytes, 12, 17, 4);          // offset
  put_le(bytes, 16, line_seqno, 4);  // seqno (one line: same as line_seqno)
  put_le(bytes, 20, line_seqno, 4);  // line_seqno
  return bytes;
}

class Pipe {
 public:
  Pipe() { REQUIRE(::pipe2(fds_, O_NONBLOCK | O_CLOEXEC) == 0); }
  ~Pipe() {
    close_write();
    ::close(fds_[0]);
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  int read_end() const { return fds_[0]; }
  void write(const void* data, std::size_t size) {
    REQUIRE(::write(fds_[1], data, size) == static_cast<ssize_t>(size));
  }
  void write(const EventBytes& bytes) { write(bytes.data(), bytes.size()); }
  void close_write() {
    if (fds_[1] >= 0) {
      ::close(fds_[1]);
      fds_[1] = -1;
    }
  }

 private:
  int fds_[2] = {-1, -1};
};

}  // namespace

SCENARIO("a kernel line event becomes an edge", "[sensor][gpio]") {
  THEN("the hand-written layout is the kernel's struct") {
    REQUIRE(sizeof(gpio_v2_line_event) == 48U);
    const EventBytes bytes = event_bytes(2500000000ULL, 2, 9);
    gpio_v2_line_event event;
    std::memcpy(&event, bytes.data(), sizeof event);
    SensorEdge edge;
    REQUIRE(fidseek::drivers::edge_from_line_event(event, &edge));
    CHECK(edge.kind == EdgeKind::kCleared);
    CHECK(edge.time_s == 2.5);
    CHECK(edge.sequence == 9U);
  }
  THEN("an id that is neither edge (1 rising, 2 falling) is refused") {
    gpio_v2_line_event event{};
    event.id = 3;
    SensorEdge edge;
    edge.sequence = 42;
    CHECK_FALSE(fidseek::drivers::edge_from_line_event(event, &edge));
    CHECK(edge.sequence == 42U);
  }
}

SCENARIO("queued line events are read without blocking", "[sensor][gpio]") {
  GIVEN("three events queued: rising at 1 s, falling at 1.25 s, rising at 2 s") {
    Pipe pipe;
    pipe.write(event_bytes(1000000000ULL, 1, 1));
    pipe.write(event_bytes(1250000000ULL, 2, 2));
    pipe.write(event_bytes(2000000000ULL, 1, 3));
    std::array<SensorEdge, 8> edges{};
    WHEN("they are read with room for eight") {
      const LineEventRead read = read_line_events(pipe.read_end(), edges.data(), edges.size());
      THEN("all three arrive in order with their times and numbers, and nothing is pending") {
        REQUIRE(read.count == 3U);
        CHECK(read.error == 0);
        CHECK_FALSE(read.more_pending);
        CHECK(edges[0].kind == EdgeKind::kFired);
        CHECK(edges[0].time_s == 1.0);
        CHECK(edges[0].sequence == 1U);
        CHECK(edges[1].kind == EdgeKind::kCleared);
        CHECK(edges[1].time_s == 1.25);
        CHECK(edges[1].sequence == 2U);
        CHECK(edges[2].kind == EdgeKind::kFired);
        CHECK(edges[2].time_s == 2.0);
        CHECK(edges[2].sequence == 3U);
      }
      AND_THEN("a second read finds nothing and is no error") {
        const LineEventRead again = read_line_events(pipe.read_end(), edges.data(), edges.size());
        CHECK(again.count == 0U);
        CHECK(again.error == 0);
      }
    }
    WHEN("they are read with room for two") {
      const LineEventRead first = read_line_events(pipe.read_end(), edges.data(), 2);
      THEN("two come now, the third is announced and comes next") {
        CHECK(first.count == 2U);
        CHECK(first.more_pending);
        const LineEventRead second = read_line_events(pipe.read_end(), edges.data(), 2);
        REQUIRE(second.count == 1U);
        CHECK_FALSE(second.more_pending);
        CHECK(edges[0].sequence == 3U);
      }
    }
  }
  GIVEN("more events than one read batch (40 > 16)") {
    Pipe pipe;
    for (std::uint32_t i = 1; i <= 40; ++i) {
      pipe.write(event_bytes(1000000ULL * i, i % 2 == 1 ? 1U : 2U, i));
    }
    std::array<SensorEdge, 64> edges{};
    const LineEventRead read = read_line_events(pipe.read_end(), edges.data(), edges.size());
    THEN("all forty arrive in order") {
      REQUIRE(read.count == 40U);
      for (std::uint32_t i = 1; i <= 40; ++i) {
        CHECK(edges[i - 1].sequence == i);
      }
    }
  }
  GIVEN("an event with an unknown id between two edges") {
    Pipe pipe;
    pipe.write(event_bytes(1000000000ULL, 1, 1));
    pipe.write(event_bytes(1100000000ULL, 7, 2));
    pipe.write(event_bytes(1200000000ULL, 2, 3));
    std::array<SensorEdge, 8> edges{};
    const LineEventRead read = read_line_events(pipe.read_end(), edges.data(), edges.size());
    THEN("it is skipped and counted, the edges around it arrive") {
      CHECK(read.count == 2U);
      CHECK(read.unknown_events == 1U);
      CHECK(edges[1].sequence == 3U);
    }
  }
}

SCENARIO("a broken line descriptor is reported, not hidden", "[sensor][gpio]") {
  std::array<SensorEdge, 4> edges{};
  WHEN("the descriptor reaches end of file (its chip went away)") {
    Pipe pipe;
    pipe.close_write();
    const LineEventRead read = read_line_events(pipe.read_end(), edges.data(), edges.size());
    THEN("the error is ENODEV") {
      CHECK(read.count == 0U);
      CHECK(read.error == ENODEV);
    }
  }
  WHEN("half an event arrives") {
    Pipe pipe;
    const EventBytes bytes = event_bytes(1, 1, 1);
    pipe.write(bytes.data(), 20);
    const LineEventRead read = read_line_events(pipe.read_end(), edges.data(), edges.size());
    THEN("the error is EPROTO") { CHECK(read.error == EPROTO); }
  }
  WHEN("the descriptor is not open") {
    const LineEventRead read = read_line_events(-1, edges.data(), edges.size());
    THEN("the error is EBADF") { CHECK(read.error == EBADF); }
  }
}

SCENARIO("reading line events does not allocate", "[sensor][gpio][allocation]") {
  Pipe pipe;
  for (std::uint32_t i = 1; i <= 20; ++i) {
    pipe.write(event_bytes(1000ULL * i, i % 2 == 1 ? 1U : 2U, i));
  }
  std::array<SensorEdge, 32> edges{};
  LineEventRead read;
  const std::size_t allocations = fidseek::test::count_allocations(
      [&] { read = read_line_events(pipe.read_end(), edges.data(), edges.size()); });
  CHECK(allocations == 0U);
  CHECK(read.count == 20U);
}
