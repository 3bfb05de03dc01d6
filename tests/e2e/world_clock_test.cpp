// World time against CLOCK_MONOTONIC: an edge's instant is the epoch plus its world time.
#include "simulation/sil/world_clock.hpp"

#include <catch2/catch.hpp>

using fidseek::sim::sil::WorldClock;

SCENARIO("World time is mapped onto CLOCK_MONOTONIC from the epoch") {
  GIVEN("a world clock started at 5 s (5e9 ns)") {
    WorldClock clock(5'000'000'000ULL);
    THEN("world time 0.25 s is 5.25e9 ns and 1 ns of world time is 1 ns") {
      CHECK(clock.monotonic_ns(0.25) == 5'250'000'000ULL);
      CHECK(clock.monotonic_ns(1e-9) == 5'000'000'001ULL);
      CHECK(clock.monotonic_ns(0.0) == 5'000'000'000ULL);
    }
    WHEN("the host clock moves on by 1 ms, then 2.5 ms") {
      const double first = clock.advance_to(5'001'000'000ULL);
      const double second = clock.advance_to(5'003'500'000ULL);
      THEN("the world advances by exactly those intervals") {
        CHECK(first == Approx(0.001).epsilon(1e-12));
        CHECK(second == Approx(0.0025).epsilon(1e-12));
      }
    }
    WHEN("the host clock does not move or goes back") {
      THEN("the world does not advance") {
        CHECK(clock.advance_to(5'000'000'000ULL) == 0.0);
        CHECK(clock.advance_to(4'000'000'000ULL) == 0.0);
      }
    }
  }
}
