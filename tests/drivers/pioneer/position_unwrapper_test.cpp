#include "drivers/pioneer/position_unwrapper.hpp"

#include <catch2/catch.hpp>

namespace arcos = fidseek::drivers::arcos;

SCENARIO("XPOS/YPOS unwrap across the 15-bit wrap") {
  arcos::PositionUnwrapper u;
  GIVEN("a base just behind its origin crossing forward") {
    // 0x7FF0 = -16 as a first sample; 0x0010 is 32 units further (0x0010 - 0x7FF0 + 0x8000).
    CHECK(u.update(0x7FF0) == -16);
    CHECK(u.update(0x0010) == 16);
    CHECK(u.update(0x7FF0) == -16);
  }
  GIVEN("bit 15 set by the controller") {
    CHECK(u.update(0x8010) == 16);  // low 15 bits only
  }
  GIVEN("a base driving 80000 units forward then back in steps of 1000") {
    std::int64_t truth = 0;
    bool all_equal = true;
    int samples = 0;
    CHECK(u.update(0) == 0);
    for (int k = 0; k < 160; ++k) {
      truth += k < 80 ? 1000 : -1000;
      const auto raw = static_cast<std::uint16_t>(((truth % 0x8000) + 0x8000) % 0x8000);
      all_equal = all_equal && u.update(raw) == truth;
      ++samples;
    }
    THEN("every sample equals the true position, through several wraps each way") {
      CHECK(samples == 160);
      CHECK(all_equal);
      CHECK(truth == 0);
    }
  }
  GIVEN("a reset") {
    CHECK(u.update(100) == 100);
    u.reset();
    THEN("the next sample starts a new track") { CHECK(u.update(0x4000) == 0x4000 - 0x8000); }
  }
}
