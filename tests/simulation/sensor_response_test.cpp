// The sensor output follows the optical condition after its response time, on and off alike.
#include "simulation/world/sensor_response.hpp"

#include <catch2/catch.hpp>

using fidseek::sim::OutputEdge;
using fidseek::sim::SensorResponse;

SCENARIO("the response time delays the output on and off") {
  GIVEN("a sensor with a 1 ms response time") {
    SensorResponse sensor(0.001);
    WHEN("the beam reaches a reflector at t = 2.0 s and stays") {
      REQUIRE_FALSE(sensor.set_condition(2.0, true));
      THEN("the output is still off 0.9 ms later and turns on at exactly 2.001 s") {
        REQUIRE_FALSE(sensor.advance_to(2.0009));
        REQUIRE_FALSE(sensor.output());
        const std::optional<OutputEdge> on = sensor.advance_to(2.0015);
        REQUIRE(on);
        REQUIRE(on->rising);
        REQUIRE(on->time == Approx(2.001).margin(1e-12));
        REQUIRE(sensor.output());
        REQUIRE_FALSE(sensor.advance_to(2.5));
      }
      AND_WHEN("the beam leaves at t = 3.0 s") {
        REQUIRE(sensor.advance_to(2.5));
        REQUIRE_FALSE(sensor.set_condition(3.0, false));
        THEN("the output turns off at exactly 3.001 s") {
          REQUIRE_FALSE(sensor.advance_to(3.0009));
          REQUIRE(sensor.output());
          const std::optional<OutputEdge> off = sensor.advance_to(3.0011);
          REQUIRE(off);
          REQUIRE_FALSE(off->rising);
          REQUIRE(off->time == Approx(3.001).margin(1e-12));
          REQUIRE_FALSE(sensor.output());
        }
      }
    }
    WHEN("the beam crosses a reflector in 0.6 ms") {
      REQUIRE_FALSE(sensor.set_condition(1.0, true));
      REQUIRE_FALSE(sensor.set_condition(1.0006, false));
      THEN("the output never turns on") {
        REQUIRE_FALSE(sensor.advance_to(5.0));
        REQUIRE_FALSE(sensor.output());
      }
    }
    WHEN("the beam is on, drops out for 0.4 ms and comes back") {
      REQUIRE_FALSE(sensor.set_condition(1.0, true));
      REQUIRE(sensor.advance_to(1.01));
      REQUIRE_FALSE(sensor.set_condition(1.02, false));
      REQUIRE_FALSE(sensor.set_condition(1.0204, true));
      THEN("the output stays on") {
        REQUIRE_FALSE(sensor.advance_to(5.0));
        REQUIRE(sensor.output());
      }
    }
    WHEN("the condition changes again after the edge fell due but before anyone looked") {
      REQUIRE_FALSE(sensor.set_condition(1.0, true));
      const std::optional<OutputEdge> on = sensor.set_condition(1.004, false);
      THEN("the due edge is reported with its own time") {
        REQUIRE(on);
        REQUIRE(on->rising);
        REQUIRE(on->time == Approx(1.001).margin(1e-12));
        const std::optional<OutputEdge> off = sensor.advance_to(1.006);
        REQUIRE(off);
        REQUIRE(off->time == Approx(1.005).margin(1e-12));
      }
    }
  }
  GIVEN("a sensor with no response time") {
    SensorResponse sensor(0.0);
    REQUIRE_FALSE(sensor.set_condition(1.25, true));
    THEN("the output follows the condition at the same instant") {
      const std::optional<OutputEdge> on = sensor.advance_to(1.25);
      REQUIRE(on);
      REQUIRE(on->time == 1.25);
    }
  }
}
