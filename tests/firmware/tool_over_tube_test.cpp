// Between runs, a sensor that reads on after a run that finished at a tube is the tool over that
// tube for as long as the arm holds, and until the park move's time is over once p parks it
// (firmware/tool_over_tube.hpp). Times by hand: the farthest joint 1.2 rad from zero at the park
// speed 0.3 rad/s takes 4 s, plus 1 s settle.
#include "firmware/tool_over_tube.hpp"

#include <catch2/catch.hpp>

using fidseek::firmware::ToolOverTube;

SCENARIO("a finished run with the sensor on holds the tool over a tube") {
  ToolOverTube tube;
  GIVEN("no run yet") {
    THEN("an active line is not the tool over a tube, at any time") {
      CHECK_FALSE(tube.update(0.0, true));
      CHECK_FALSE(tube.update(-5.0, true));
      CHECK_FALSE(tube.update(1.0, true));
    }
  }
  GIVEN("a run finished with the sensor off and its last fiducial missed") {
    tube.run_finished(false, false);
    THEN("a line that comes on later is not exempt") {
      CHECK_FALSE(tube.update(20.0, true));
      CHECK_FALSE(tube.came_on());
      CHECK_FALSE(tube.holding());
    }
  }
  GIVEN("a run finished with the sensor on, but its last fiducial missed or the arm not held") {
    tube.run_finished(true, false);
    THEN("the line on is unexplained: not exempt, now or later") {
      CHECK_FALSE(tube.holding());
      CHECK_FALSE(tube.update(1.0, true));
      CHECK_FALSE(tube.came_on());
      CHECK_FALSE(tube.update(100.0, true));
    }
  }
  GIVEN("a run finished with the sensor on") {
    tube.run_finished(true, true);
    THEN("the line on is the tube for as long as the arm holds, however long") {
      CHECK(tube.holding());
      CHECK(tube.update(10.0, true));
      CHECK_FALSE(tube.came_on());  // the run's end said so already
      CHECK(tube.update(1000.0, true));
      CHECK_FALSE(tube.left_tube());
    }
    WHEN("the beam flickers at the reflector's edge while the arm holds") {
      REQUIRE(tube.update(10.0, true));
      CHECK_FALSE(tube.update(10.01, false));
      CHECK(tube.left_tube());
      THEN("a line on again is still the tube, and the flicker is said once, not each time") {
        CHECK(tube.update(10.02, true));
        CHECK_FALSE(tube.came_on());
        CHECK_FALSE(tube.update(10.03, false));
        CHECK_FALSE(tube.left_tube());
        CHECK(tube.update(500.0, true));
        CHECK_FALSE(tube.came_on());
      }
    }
    WHEN("p parks the arm at t = 100 s with the farthest joint 1.2 rad out, at 0.3 rad/s") {
      REQUIRE(tube.update(99.0, true));
      tube.parking(100.0, 1.2, 0.3);
      THEN("the line may stay on until 100 + 4 + 1 = 105 s, not after, nor again later") {
        CHECK_FALSE(tube.holding());
        CHECK(tube.update(104.9, true));
        CHECK_FALSE(tube.update(105.1, true));
        CHECK_FALSE(tube.left_tube());
        CHECK_FALSE(tube.update(106.0, false));
        CHECK_FALSE(tube.update(107.0, true));
      }
      THEN("the line going off while it parks is the tool leaving the tube, said once") {
        CHECK(tube.update(101.0, true));
        CHECK_FALSE(tube.update(102.0, false));
        CHECK(tube.left_tube());
        CHECK(tube.update(102.5, true));  // the beam crosses the reflector's edge on its way up
        CHECK_FALSE(tube.update(103.0, false));
        CHECK_FALSE(tube.left_tube());
      }
    }
  }
  GIVEN("a run that found its last fiducial but ended with the line off (the base still rolling)") {
    tube.run_finished(false, true);
    CHECK_FALSE(tube.update(1.0, false));
    WHEN("the beam settles onto the reflector 40 s later, the arm still holding") {
      THEN("the line on is that tube, said once, not a stuck sensor") {
        CHECK(tube.update(40.0, true));
        CHECK(tube.came_on());
        CHECK(tube.update(60.0, true));
        CHECK_FALSE(tube.came_on());
      }
    }
    WHEN("p parks the arm first") {
      tube.parking(5.0, 1.2, 0.3);
      THEN("a line on after the park move's 5 s is a stuck sensor") {
        CHECK(tube.update(9.9, true));
        CHECK_FALSE(tube.came_on());  // the arm is parking: not 'holds over the tube'
        CHECK_FALSE(tube.update(10.1, true));
      }
    }
  }
  GIVEN("the arm parked with no tube held") {
    tube.run_finished(false, false);
    tube.parking(5.0, 1.2, 0.3);
    THEN("parking grants nothing") { CHECK_FALSE(tube.update(6.0, true)); }
  }
}
