// The GPIO source against a real kernel GPIO chip: the configfs GPIO simulator (gpio-sim) or a
// board with a line you can drive. Hidden (tag [.gpio-sim]): it runs only when asked for, with
//   FIDSEEK_GPIO_SIM_CHIP=/dev/gpiochipN      the simulated chip
//   FIDSEEK_GPIO_SIM_OFFSET=3                 the line
//   FIDSEEK_GPIO_SIM_PULL=/sys/devices/platform/gpio-sim.0/gpiochipN/sim_gpio3/pull
// and fails if they are missing (drivers/sensor/README.md shows the set-up).

#include <catch2/catch.hpp>

#include <time.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "drivers/sensor/gpio_edge_source.hpp"

using fidseek::drivers::EdgeKind;
using fidseek::drivers::GpioEdgeSource;
using fidseek::drivers::GpioSensorConfig;
using fidseek::drivers::SensorEdge;
using fidseek::drivers::SensorHealth;
using fidseek::drivers::SensorPoll;

namespace {

std::string required_env(const char* name) {
  const char* value = std::getenv(name);
  INFO("environment variable " << name);
  REQUIRE(value != nullptr);
  return value;
}

double monotonic_s() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) / 1e9;
}

void set_pull(const std::string& path, const char* pull) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  REQUIRE(file != nullptr);
  REQUIRE(std::fputs(pull, file) >= 0);
  REQUIRE(std::fclose(file) == 0);
}

// Polls until one edge arrives or a second passes (waiting for the kernel, not measuring it).
SensorPoll wait_for_edge(GpioEdgeSource& source, SensorEdge* edge) {
  const double give_up = monotonic_s() + 1.0;
  SensorPoll poll;
  do {
    poll = source.poll(edge, 1, monotonic_s());
    if (poll.count > 0) {
      break;
    }
    const timespec pause{0, 1000000};
    ::nanosleep(&pause, nullptr);
  } while (monotonic_s() < give_up);
  return poll;
}

}  // namespace

SCENARIO("edges on a simulated GPIO line arrive with kernel timestamps", "[.gpio-sim]") {
  GpioSensorConfig config;
  config.chip_path = required_env("FIDSEEK_GPIO_SIM_CHIP");
  config.line_offset =
      static_cast<std::uint32_t>(std::stoul(required_env("FIDSEEK_GPIO_SIM_OFFSET")));
  const std::string pull = required_env("FIDSEEK_GPIO_SIM_PULL");
  std::array<SensorEdge, 1> edge{};

  GIVEN("an active-high line pulled down") {
    set_pull(pull, "pull-down");
    GpioEdgeSource source(config);
    REQUIRE(source.start(monotonic_s()));
    SensorPoll idle = source.poll(edge.data(), edge.size(), monotonic_s());
    REQUIRE(idle.health == SensorHealth::kOk);
    CHECK_FALSE(idle.active);
    WHEN("it is pulled up, then down") {
      const double before_rise = monotonic_s();
      set_pull(pull, "pull-up");
      const SensorPoll rose = wait_for_edge(source, edge.data());
      const double after_rise = monotonic_s();
      REQUIRE(rose.count == 1U);
      const SensorEdge first = edge[0];
      set_pull(pull, "pull-down");
      const SensorPoll fell = wait_for_edge(source, edge.data());
      REQUIRE(fell.count == 1U);
      THEN("a fired edge 1 stamped between the write and its arrival, then cleared edge 2") {
        CHECK(first.kind == EdgeKind::kFired);
        CHECK(first.sequence == 1U);
        CHECK(first.time_s >= before_rise);
        CHECK(first.time_s <= after_rise);
        CHECK(rose.active);
        CHECK(edge[0].kind == EdgeKind::kCleared);
        CHECK(edge[0].sequence == 2U);
        CHECK(edge[0].time_s > first.time_s);
        CHECK_FALSE(fell.active);
        CHECK(source.lost_edges() == 0U);
      }
    }
  }
  GIVEN("an active-low line pulled down") {
    set_pull(pull, "pull-down");
    config.active_low = true;
    GpioEdgeSource source(config);
    REQUIRE(source.start(monotonic_s()));
    THEN("its initial level is active") {
      const SensorPoll poll = source.poll(edge.data(), edge.size(), monotonic_s());
      CHECK(poll.active);
    }
    set_pull(pull, "pull-down");
  }
}
