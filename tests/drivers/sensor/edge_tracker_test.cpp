// Level, lost-edge counting and the stuck-sensor bound, with hand-made edge sequences.

#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "drivers/sensor/edge_tracker.hpp"

using fidseek::drivers::EdgeKind;
using fidseek::drivers::EdgeTracker;
using fidseek::drivers::SensorEdge;

namespace {

SensorEdge edge(EdgeKind kind, double time_s, std::uint32_t sequence) {
  SensorEdge result;
  result.kind = kind;
  result.time_s = time_s;
  result.sequence = sequence;
  return result;
}

}  // namespace

SCENARIO("the tracker follows the level and counts sequence gaps", "[sensor][tracker]") {
  GIVEN("a line that starts inactive with no edges yet") {
    EdgeTracker tracker(2.0);
    tracker.reset(false, 10.0, 0);
    WHEN("edges 1, 2, 3 arrive in order") {
      CHECK(tracker.record(edge(EdgeKind::kFired, 10.1, 1)) == 0U);
      CHECK(tracker.active());
      CHECK(tracker.record(edge(EdgeKind::kCleared, 10.2, 2)) == 0U);
      CHECK_FALSE(tracker.active());
      CHECK(tracker.record(edge(EdgeKind::kFired, 10.3, 3)) == 0U);
      THEN("nothing is lost") {
        CHECK(tracker.lost_edges() == 0U);
        CHECK(tracker.last_sequence() == 3U);
      }
    }
    WHEN("edge 1 is followed by edge 4") {
      CHECK(tracker.record(edge(EdgeKind::kFired, 10.1, 1)) == 0U);
      const std::uint32_t missing = tracker.record(edge(EdgeKind::kCleared, 10.4, 4));
      THEN("edges 2 and 3 are reported lost and the level is the newest edge's") {
        CHECK(missing == 2U);
        CHECK(tracker.lost_edges() == 2U);
        CHECK_FALSE(tracker.active());
      }
    }
    WHEN("the first edge seen is number 3") {
      CHECK(tracker.record(edge(EdgeKind::kFired, 10.1, 3)) == 2U);
      THEN("edges 1 and 2 count as lost") { CHECK(tracker.lost_edges() == 2U); }
    }
    WHEN("an edge repeats an old number") {
      CHECK(tracker.record(edge(EdgeKind::kFired, 10.1, 1)) == 0U);
      CHECK(tracker.record(edge(EdgeKind::kCleared, 10.2, 2)) == 0U);
      CHECK(tracker.record(edge(EdgeKind::kFired, 10.3, 2)) == 0U);
      THEN("it counts as out of order, not as four billion lost edges") {
        CHECK(tracker.out_of_order() == 1U);
        CHECK(tracker.lost_edges() == 0U);
        CHECK(tracker.last_sequence() == 2U);
      }
    }
  }
  GIVEN("a count about to wrap at 2^32") {
    EdgeTracker tracker(2.0);
    tracker.reset(false, 0.0, 0xFFFFFFFEU);
    THEN("0xFFFFFFFF, 0, 1 follow each other without a gap") {
      CHECK(tracker.record(edge(EdgeKind::kFired, 0.1, 0xFFFFFFFFU)) == 0U);
      CHECK(tracker.record(edge(EdgeKind::kCleared, 0.2, 0U)) == 0U);
      CHECK(tracker.record(edge(EdgeKind::kFired, 0.3, 1U)) == 0U);
      CHECK(tracker.lost_edges() == 0U);
      CHECK(tracker.out_of_order() == 0U);
    }
  }
}

SCENARIO("a line active for longer than the bound is stuck", "[sensor][tracker][stuck]") {
  GIVEN("a bound of 2 s and a rising edge at t = 10 s") {
    EdgeTracker tracker(2.0);
    tracker.reset(false, 9.0, 0);
    (void)tracker.record(edge(EdgeKind::kFired, 10.0, 1));
    THEN("it is not stuck at 11.9 s and at exactly 12 s, and is stuck at 12.1 s") {
      CHECK(tracker.active_for(11.5) == Approx(1.5));
      CHECK_FALSE(tracker.stuck(11.9));
      CHECK_FALSE(tracker.stuck(12.0));
      CHECK(tracker.stuck(12.1));
    }
    WHEN("the line falls at 13 s") {
      (void)tracker.record(edge(EdgeKind::kCleared, 13.0, 2));
      THEN("it is no longer stuck, however long it stays inactive") {
        CHECK_FALSE(tracker.stuck(13.0));
        CHECK_FALSE(tracker.stuck(100.0));
        CHECK(tracker.active_for(100.0) == 0.0);
      }
    }
    WHEN("it falls at 11 s and rises again at 11.5 s") {
      (void)tracker.record(edge(EdgeKind::kCleared, 11.0, 2));
      (void)tracker.record(edge(EdgeKind::kFired, 11.5, 3));
      THEN("the bound counts from the new rise") {
        CHECK_FALSE(tracker.stuck(13.4));
        CHECK(tracker.stuck(13.6));
      }
    }
  }
  GIVEN("a line already active when it is opened at t = 50 s") {
    EdgeTracker tracker(2.0);
    tracker.reset(true, 50.0, 0);
    THEN("the bound counts from the opening") {
      CHECK(tracker.active());
      CHECK_FALSE(tracker.stuck(51.9));
      CHECK(tracker.stuck(52.1));
    }
  }
  GIVEN("an infinite bound") {
    EdgeTracker tracker(std::numeric_limits<double>::infinity());
    tracker.reset(true, 0.0, 0);
    THEN("the check is off") { CHECK_FALSE(tracker.stuck(1e9)); }
  }
  THEN("a bound that is not a positive duration is a configuration error") {
    CHECK_THROWS_AS(EdgeTracker(0.0), std::invalid_argument);
    CHECK_THROWS_AS(EdgeTracker(-1.0), std::invalid_argument);
    CHECK_THROWS_AS(EdgeTracker(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  }
}

SCENARIO("device nanoseconds convert to seconds", "[sensor][units]") {
  CHECK(fidseek::drivers::seconds_from_nanoseconds(1500000000ULL) == 1.5);
  CHECK(fidseek::drivers::seconds_from_nanoseconds(0) == 0.0);
  CHECK(fidseek::drivers::nanoseconds_from_seconds(2.25) == 2250000000ULL);
  CHECK(fidseek::drivers::nanoseconds_from_seconds(-1.0) == 0ULL);
}
