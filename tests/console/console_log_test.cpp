// The log pane: the fixed ring, and the lines made from snapshots (events, link changes),
// each expected line written out by hand.

#include <catch2/catch.hpp>
#include <string>

#include "algorithms/search/search_status.hpp"
#include "console/console_model.hpp"
#include "console/log_ring.hpp"

using fidseek::Vec2;
using fidseek::console::ConsoleConfig;
using fidseek::console::ConsoleModel;
using fidseek::console::ConsoleSnapshot;
using fidseek::console::LinkState;
using fidseek::console::LogRing;
using fidseek::mission::EventKind;
using fidseek::mission::FiducialRecord;
using fidseek::mission::FiducialState;
using fidseek::mission::MissionEvent;

namespace {

MissionEvent event(EventKind kind, double time, int fiducial, int point = -1, int code = 0) {
  MissionEvent e;
  e.kind = kind;
  e.time = time;
  e.fiducial = fiducial;
  e.point = point;
  e.code = code;
  return e;
}

ConsoleSnapshot two_fiducials(double time) {
  ConsoleSnapshot s;
  s.time = time;
  static_cast<void>(s.fiducials.push_back(Vec2(0.94, 0.34)));
  static_cast<void>(s.fiducials.push_back(Vec2(1.14, 0.32)));
  static_cast<void>(s.records.push_back(FiducialRecord{}));
  static_cast<void>(s.records.push_back(FiducialRecord{}));
  return s;
}

std::string newest(const ConsoleModel& model) { return model.log().newest(); }

}  // namespace

SCENARIO("The log ring keeps the newest lines and counts what it dropped") {
  LogRing<3, 8> ring;
  GIVEN("five lines pushed into room for three") {
    for (const char* line : {"one", "two", "three", "four", "five"}) {
      CHECK(ring.push(line));
    }
    THEN("the last three remain, oldest first, and two were dropped") {
      REQUIRE(ring.size() == 3);
      CHECK(std::string(ring.line(0)) == "three");
      CHECK(std::string(ring.line(1)) == "four");
      CHECK(std::string(ring.line(2)) == "five");
      CHECK(ring.total() == 5);
      CHECK(ring.dropped() == 2);
    }
  }
  GIVEN("a line longer than a slot") {
    THEN("it is cut to 7 characters and push says so") {
      CHECK_FALSE(ring.push("abcdefghij"));
      CHECK(std::string(ring.newest()) == "abcdefg");
    }
  }
}

SCENARIO("Mission events become log lines with their time") {
  ConsoleModel model{ConsoleConfig{}};
  model.update(two_fiducials(0.0));
  GIVEN("an interception of the second fiducial with t_i 1.234 s and e_i 4.6 mm") {
    ConsoleSnapshot s = two_fiducials(12.5);
    s.records[1].state = FiducialState::kIntercepted;
    s.records[1].search_time = 1.234;
    s.records[1].position_error = 0.0046;
    static_cast<void>(s.events.push_back(event(EventKind::kIntercepted, 12.5, 1)));
    model.update(s);
    THEN("the line numbers it 2, as the paper's table 1 does") {
      CHECK(newest(model) == "  12.5 f2 hit t_i 1.23 s e_i 4.6 mm");
    }
  }
  GIVEN("a search of 17 points for the first fiducial, and a miss") {
    ConsoleSnapshot s = two_fiducials(3.0);
    static_cast<void>(s.events.push_back(event(EventKind::kSearchStarted, 2.7, 0, 17)));
    static_cast<void>(s.events.push_back(event(EventKind::kMissed, 3.0, 0)));
    model.update(s);
    THEN("both lines are there in order, stamped with the session clock of the cycle") {
      // One clock in the pane: the events' own mission times (2.7 s) are not mixed in.
      const auto& log = model.log();
      REQUIRE(log.size() >= 2);
      CHECK(std::string(log.line(log.size() - 2)) == "   3.0 f1 search, 17 points");
      CHECK(std::string(log.line(log.size() - 1)) == "   3.0 f1 MISSED");
    }
  }
  GIVEN("the second fiducial put back ahead of the reach by a hit's observation") {
    ConsoleSnapshot s = two_fiducials(6.0);
    static_cast<void>(s.events.push_back(event(EventKind::kWaitingForReach, 6.0, 1)));
    model.update(s);
    THEN("the line says it is waited for, not missed") {
      CHECK(newest(model) == "   6.0 f2 out of reach ahead: waiting");
    }
  }
  GIVEN("a failed plan with status kNoReachablePoint") {
    ConsoleSnapshot s = two_fiducials(4.0);
    static_cast<void>(s.events.push_back(
        event(EventKind::kPlanFailed, 4.0, 1, -1,
              static_cast<int>(fidseek::search::SearchStatus::kNoReachablePoint))));
    model.update(s);
    THEN("the status is named") { CHECK(newest(model) == "   4.0 f2 no plan: no reachable point"); }
  }
  GIVEN("the same failure three cycles running, then something else") {
    for (const double t : {7.0, 7.1, 7.2}) {
      ConsoleSnapshot s = two_fiducials(t);
      static_cast<void>(s.events.push_back(
          event(EventKind::kPlanFailed, t, 0, -1,
                static_cast<int>(fidseek::search::SearchStatus::kInvalidParameters))));
      model.update(s);
    }
    const std::size_t lines = model.log().size();
    THEN("one line counts them, stamped with the latest time") {
      CHECK(newest(model) == "   7.2 f1 no plan: invalid parameters (x3)");
      ConsoleSnapshot s = two_fiducials(7.3);
      static_cast<void>(s.events.push_back(event(EventKind::kMissed, 7.3, 0)));
      model.update(s);
      CHECK(model.log().size() == lines + 1);
      CHECK(newest(model) == "   7.3 f1 MISSED");
    }
  }
  GIVEN("a point reached (not logged by default)") {
    const std::size_t before = model.log().total();
    ConsoleSnapshot s = two_fiducials(5.0);
    static_cast<void>(s.events.push_back(event(EventKind::kPointReached, 5.0, 0, 2)));
    model.update(s);
    THEN("the log does not grow") { CHECK(model.log().total() == before); }
  }
  GIVEN("a console that logs points reached") {
    ConsoleConfig config;
    config.log_points_reached = true;
    ConsoleModel verbose(config);
    ConsoleSnapshot s = two_fiducials(5.0);
    static_cast<void>(s.events.push_back(event(EventKind::kPointReached, 5.0, 0, 2)));
    verbose.update(s);
    THEN("point index 2 is the third point") {
      CHECK(newest(verbose) == "   5.0 f1 point 3 reached");
    }
  }
  GIVEN("a cycle whose events overflowed") {
    ConsoleSnapshot s = two_fiducials(6.0);
    s.events_overflowed = true;
    model.update(s);
    THEN("the log says some were lost") {
      CHECK(newest(model) == "   6.0 events lost: >16 in a cycle");
    }
  }
}

SCENARIO("Link changes and the e-stop are logged once, when they happen") {
  ConsoleModel model{ConsoleConfig{}};
  ConsoleSnapshot s;
  model.update(s);
  THEN("the first snapshot logs the three links, one line each") {
    REQUIRE(model.log().size() == 3);
    CHECK(std::string(model.log().line(0)) == "   0.0 base connecting");
    CHECK(std::string(model.log().line(1)) == "   0.0 arm connecting");
    CHECK(std::string(model.log().line(2)) == "   0.0 sensor connecting");
  }
  WHEN("the base connects") {
    s.time = 0.1;
    s.base_link.state = LinkState::kConnected;
    CHECK(s.base_link.set_message("/dev/ttyS0"));
    model.update(s);
    THEN("one line names it with its message") {
      CHECK(newest(model) == "   0.1 base connected: /dev/ttyS0");
    }
    AND_WHEN("the same state comes again with another message") {
      const std::size_t before = model.log().total();
      s.time = 0.2;
      CHECK(s.base_link.set_message("/dev/ttyS0 9600"));
      model.update(s);
      THEN("nothing is logged") { CHECK(model.log().total() == before); }
    }
  }
  WHEN("the arm is lost") {
    s.time = 7.0;
    s.arm_link.state = LinkState::kLost;
    model.update(s);
    THEN("the line says so") { CHECK(newest(model) == "   7.0 arm lost"); }
  }
  WHEN("the firmware reports an e-stop") {
    s.time = 8.0;
    s.emergency_stopped = true;
    model.update(s);
    THEN("it is logged once") {
      CHECK(newest(model) == "   8.0 E-STOP: base stopped, arm held");
      const std::size_t before = model.log().total();
      model.update(s);
      CHECK(model.log().total() == before);
    }
  }
  WHEN("the firmware adds a note") {
    s.time = 9.5;
    model.update(s);
    CHECK(model.note("config loaded"));
    THEN("it carries the snapshot's time") { CHECK(newest(model) == "   9.5 config loaded"); }
  }
}

TEST_CASE("A link message longer than its field is cut, and says so") {
  fidseek::console::LinkStatus link;
  const std::string long_text(60, 'x');
  CHECK_FALSE(link.set_message(long_text.c_str()));
  CHECK(std::string(link.message) == std::string(39, 'x'));
  CHECK(link.set_message(nullptr));
  CHECK(std::string(link.message).empty());
}
