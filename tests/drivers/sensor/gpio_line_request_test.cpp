// The GPIO v2 line request built for the sensor, checked field by field against the uAPI's
// numeric values (linux/gpio.h: flag bits USED=0, ACTIVE_LOW=1, INPUT=2, OUTPUT=3,
// EDGE_RISING=4, EDGE_FALLING=5; attribute id DEBOUNCE=3), written here as plain numbers.

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>

#include "drivers/sensor/gpio_line_request.hpp"

using fidseek::drivers::build_line_request;
using fidseek::drivers::GpioLineSettings;
using fidseek::drivers::LineRequestError;

namespace {

constexpr std::uint64_t kInputBothEdges = (1ULL << 2) | (1ULL << 4) | (1ULL << 5);  // 0x34
constexpr std::uint64_t kActiveLowBit = 1ULL << 1;

bool all_zero(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    if (bytes[i] != 0) {
      return false;
    }
  }
  return true;
}

}  // namespace

SCENARIO("the sensor line request asks for an input with both edges", "[sensor][gpio]") {
  GIVEN("line 17, active high, no debounce") {
    GpioLineSettings settings;
    settings.offset = 17;
    settings.consumer = "fidseek-sensor";
    gpio_v2_line_request request;
    std::memset(&request, 0xA5, sizeof request);  // build must clear what it does not set
    REQUIRE(build_line_request(settings, &request) == LineRequestError::kNone);
    THEN("one line, offset 17, flags INPUT|EDGE_RISING|EDGE_FALLING = 0x34, no attributes") {
      CHECK(request.num_lines == 1U);
      CHECK(request.offsets[0] == 17U);
      CHECK(request.config.flags == 0x34U);
      CHECK(request.config.flags == kInputBothEdges);
      CHECK(request.config.num_attrs == 0U);
      CHECK(std::strcmp(request.consumer, "fidseek-sensor") == 0);
      CHECK(request.event_buffer_size == 0U);
    }
    THEN("padding, other offsets and unused attributes are zero, as the kernel requires") {
      CHECK(all_zero(request.padding, sizeof request.padding));
      CHECK(all_zero(request.config.padding, sizeof request.config.padding));
      CHECK(all_zero(&request.offsets[1], sizeof request.offsets - sizeof request.offsets[0]));
      CHECK(all_zero(request.config.attrs, sizeof request.config.attrs));
      // The label is NUL-padded to the end of its 32-byte field.
      CHECK(all_zero(request.consumer + 14, sizeof request.consumer - 14));
    }
  }
  GIVEN("an active-low line with 5 ms debounce and a 64-event buffer") {
    GpioLineSettings settings;
    settings.offset = 3;
    settings.active_low = true;
    settings.debounce_us = 5000;
    settings.event_buffer_size = 64;
    gpio_v2_line_request request;
    REQUIRE(build_line_request(settings, &request) == LineRequestError::kNone);
    THEN("the flags add ACTIVE_LOW: 0x36") {
      CHECK(request.config.flags == 0x36U);
      CHECK(request.config.flags == (kInputBothEdges | kActiveLowBit));
    }
    THEN("one debounce attribute (id 3) of 5000 us applies to line 0 of the request") {
      REQUIRE(request.config.num_attrs == 1U);
      CHECK(request.config.attrs[0].attr.id == 3U);
      CHECK(request.config.attrs[0].attr.padding == 0U);
      CHECK(request.config.attrs[0].attr.debounce_period_us == 5000U);
      CHECK(request.config.attrs[0].mask == 1U);
      CHECK(all_zero(&request.config.attrs[1],
                     sizeof request.config.attrs - sizeof request.config.attrs[0]));
    }
    THEN("the event buffer suggestion is passed on") { CHECK(request.event_buffer_size == 64U); }
    THEN("the default consumer label is used") {
      CHECK(std::strcmp(request.consumer, "fidseek-sensor") == 0);
    }
  }
}

SCENARIO("a consumer label that does not fit is refused", "[sensor][gpio]") {
  gpio_v2_line_request request{};
  GpioLineSettings settings;
  WHEN("the label has 31 characters") {
    settings.consumer = "abcdefghijklmnopqrstuvwxyz01234";
    THEN("it fits with its terminator") {
      REQUIRE(build_line_request(settings, &request) == LineRequestError::kNone);
      CHECK(std::strcmp(request.consumer, "abcdefghijklmnopqrstuvwxyz01234") == 0);
    }
  }
  WHEN("the label has 32 characters") {
    settings.consumer = "abcdefghijklmnopqrstuvwxyz012345";
    THEN("it is refused rather than cut") {
      CHECK(build_line_request(settings, &request) == LineRequestError::kConsumerTooLong);
    }
  }
  WHEN("there is no label") {
    settings.consumer = "";
    THEN("it is refused") {
      CHECK(build_line_request(settings, &request) == LineRequestError::kNoConsumer);
    }
  }
}
