// The surveyed-leans log line (console/survey_text.hpp), each figure worked out by hand.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>

#include "console/console_model.hpp"
#include "console/survey_text.hpp"

using fidseek::FixedVector;
using fidseek::Vec2;
using fidseek::console::format_surveyed_leans;
using fidseek::mission::kMaxFiducials;

SCENARIO("the surveyed leans are listed in degrees from vertical, tube by tube") {
  FixedVector<Vec2, kMaxFiducials> leans;
  char out[192];
  GIVEN("no survey") {
    THEN("there is no line") {
      CHECK_FALSE(format_surveyed_leans(leans, out, sizeof out));
      CHECK(std::string(out).empty());
    }
  }
  GIVEN("three tubes: 0.1 rad toward +x, upright, and tangents (0.1, 0.2)") {
    static_cast<void>(leans.push_back(Vec2(std::tan(0.1), 0.0)));  // 0.1 rad = 5.73 deg
    static_cast<void>(leans.push_back(Vec2(0.0, 0.0)));
    // atan(hypot(0.1, 0.2)) = atan(0.22361) = 0.21996 rad = 12.60 deg.
    static_cast<void>(leans.push_back(Vec2(0.1, 0.2)));
    REQUIRE(format_surveyed_leans(leans, out, sizeof out));
    CHECK(std::string(out) == "surveyed tube leans, deg: f1 5.7 f2 0.0 f3 12.6 (6DOF methods)");
    THEN("a buffer one byte short gives no line rather than a cut one") {
      const std::size_t needed = std::strlen(out) + 1;
      char small[192];
      CHECK_FALSE(format_surveyed_leans(leans, small, needed - 1));
      CHECK(std::string(small).empty());
      CHECK(format_surveyed_leans(leans, small, needed));
    }
  }
  GIVEN(
      "the longest line a configuration allows: 16 tubes, each with two digits before the point") {
    // 0.5 rad on one axis is 28.6 deg (both axes at 0.5 rad, 37.7 deg, print as long).
    for (std::size_t i = 0; i < kMaxFiducials; ++i) {
      static_cast<void>(leans.push_back(Vec2(std::tan(0.5), 0.0)));
    }
    REQUIRE(format_surveyed_leans(leans, out, sizeof out));
    THEN("it ends with the sixteenth and fits a log line whole (time stamp included)") {
      const std::string line(out);
      CHECK(line.find(" f16 28.6 (6DOF methods)") != std::string::npos);
      CHECK(line.size() + 8 < fidseek::console::kLogLineLength);
    }
  }
}
