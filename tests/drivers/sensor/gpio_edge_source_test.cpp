// The GPIO source where there is no GPIO chip: configuration checks, the messages for a missing
// chip and for a path that is no chip, the retry interval, and the fault state of poll().

#include <catch2/catch.hpp>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "drivers/sensor/gpio_edge_source.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::drivers::GpioEdgeSource;
using fidseek::drivers::GpioSensorConfig;
using fidseek::drivers::SensorEdge;
using fidseek::drivers::SensorHealth;
using fidseek::drivers::SensorPoll;

namespace {

bool contains(const char* text, const std::string& part) {
  return std::string(text).find(part) != std::string::npos;
}

std::string temp_path(const char* name) {
  return "/tmp/fidseek-sensor-test-" + std::to_string(::getpid()) + "-" + name;
}

}  // namespace

SCENARIO("a missing GPIO chip is a fault that names the chip, the line and the error",
         "[sensor][gpio]") {
  GIVEN("a configuration pointing at a chip that does not exist") {
    GpioSensorConfig config;
    config.chip_path = "/dev/gpiochip-fidseek-missing";
    config.line_offset = 5;
    GpioEdgeSource source(config);
    WHEN("it is started") {
      const bool started = source.start(0.0);
      THEN("start fails with a message naming path, line and the system error") {
        CHECK_FALSE(started);
        CHECK_FALSE(source.is_open());
        INFO(source.message());
        CHECK(contains(source.message(), "/dev/gpiochip-fidseek-missing"));
        CHECK(contains(source.message(), "line 5"));
        CHECK(contains(source.message(), "No such file or directory"));
      }
      AND_WHEN("it is polled") {
        std::array<SensorEdge, 4> edges{};
        const SensorPoll poll = source.poll(edges.data(), edges.size(), 0.1);
        THEN("it reports a fault, no edges and no level") {
          CHECK(poll.health == SensorHealth::kFault);
          CHECK(poll.count == 0U);
          CHECK_FALSE(poll.active);
          CHECK_FALSE(poll.fired());
        }
      }
    }
  }
}

SCENARIO("a path that is not a GPIO chip fails at the line request", "[sensor][gpio]") {
  GpioSensorConfig config;
  config.chip_path = "/dev/null";
  config.line_offset = 12;
  GpioEdgeSource source(config);
  CHECK_FALSE(source.start(0.0));
  INFO(source.message());
  CHECK(contains(source.message(), "/dev/null line 12"));
  CHECK(contains(source.message(), "GPIO_V2_GET_LINE_IOCTL"));
}

SCENARIO("after a fault the source retries at its interval", "[sensor][gpio]") {
  GIVEN("a chip path that does not exist yet and a 1 s retry interval") {
    const std::string path = temp_path("gpiochip");
    std::remove(path.c_str());
    GpioSensorConfig config;
    config.chip_path = path;
    config.retry_interval_s = 1.0;
    GpioEdgeSource source(config);
    REQUIRE_FALSE(source.start(10.0));
    REQUIRE(contains(source.message(), "cannot open the GPIO chip"));
    WHEN("a file (not a chip) appears at the path") {
      std::FILE* file = std::fopen(path.c_str(), "w");
      REQUIRE(file != nullptr);
      std::fclose(file);
      std::array<SensorEdge, 4> edges{};
      THEN("a poll before the interval does not retry, one after it does") {
        (void)source.poll(edges.data(), edges.size(), 10.9);
        CHECK(contains(source.message(), "cannot open the GPIO chip"));
        (void)source.poll(edges.data(), edges.size(), 11.0);
        CHECK(contains(source.message(), "cannot request the line"));
      }
      std::remove(path.c_str());
    }
  }
}

SCENARIO("a bad GPIO configuration is refused at construction", "[sensor][gpio]") {
  GpioSensorConfig config;
  WHEN("the chip path is empty") {
    config.chip_path = "";
    THEN("it throws") { CHECK_THROWS_AS(GpioEdgeSource(config), std::invalid_argument); }
  }
  WHEN("the consumer label is longer than 31 characters") {
    config.consumer = std::string(32, 'x');
    THEN("it throws, naming the label") {
      CHECK_THROWS_WITH(GpioEdgeSource(config), Catch::Contains(std::string(32, 'x')));
    }
  }
  WHEN("the stuck bound is zero") {
    config.stuck_after_s = 0.0;
    THEN("it throws") { CHECK_THROWS_AS(GpioEdgeSource(config), std::invalid_argument); }
  }
  WHEN("the retry interval is negative") {
    config.retry_interval_s = -1.0;
    THEN("it throws") { CHECK_THROWS_AS(GpioEdgeSource(config), std::invalid_argument); }
  }
  WHEN("the configuration is good") {
    config.line_offset = 23;
    config.active_low = true;
    config.debounce_us = 2000;
    GpioEdgeSource source(config);
    THEN("the request it will hand the kernel carries it: flags 0x36, debounce 2000 us") {
      CHECK(source.line_offset() == 23U);
      CHECK(source.request().offsets[0] == 23U);
      CHECK(source.request().config.flags == 0x36U);
      CHECK(source.request().config.attrs[0].attr.debounce_period_us == 2000U);
      CHECK(std::strcmp(source.chip_path(), "/dev/gpiochip0") == 0);
    }
  }
}

SCENARIO("polling a faulted GPIO source does not allocate, retries included",
         "[sensor][gpio][allocation]") {
  GpioSensorConfig config;
  config.chip_path = "/dev/gpiochip-fidseek-missing";
  config.retry_interval_s = 0.5;
  GpioEdgeSource source(config);
  (void)source.start(0.0);
  std::array<SensorEdge, 8> edges{};
  SensorPoll last;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    for (int i = 1; i <= 10; ++i) {
      last = source.poll(edges.data(), edges.size(), 0.5 * i);
    }
  });
  CHECK(allocations == 0U);
  CHECK(last.health == SensorHealth::kFault);
}
