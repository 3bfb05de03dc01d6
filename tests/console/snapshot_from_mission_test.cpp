// fill_from_mission against a real mission: what it copies, and the tool point's frame.

#include <catch2/catch.hpp>
#include <cmath>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "console/snapshot_from_mission.hpp"

using fidseek::Vec2;
using fidseek::console::ConsoleSnapshot;
using fidseek::console::fill_from_mission;
using fidseek::mission::EventKind;
using fidseek::mission::FiducialSearchMission;
using fidseek::mission::MissionConfig;
using fidseek::mission::MissionInputs;
using fidseek::mission::MissionOutputs;
using fidseek::mission::MissionPhase;

namespace {

constexpr double kPi = 3.14159265358979323846;

MissionConfig table_1() {
  MissionConfig config;
  const double x[6] = {0.94, 1.14, 1.37, 1.57, 1.82, 2.00};
  const double y[6] = {0.34, 0.32, 0.37, 0.32, 0.34, 0.32};
  for (int i = 0; i < 6; ++i) {
    static_cast<void>(config.fiducials.push_back(Vec2(x[i], y[i])));
  }
  config.base_speed = 0.015;
  return config;
}

}  // namespace

SCENARIO("The console's snapshot is filled from the mission and its step") {
  const MissionConfig config = table_1();
  FiducialSearchMission mission(config);
  MissionInputs in;
  MissionOutputs out;
  in.base.valid = true;
  in.base.position = Vec2(0.0, 0.0);
  in.arm.valid = true;

  GIVEN("a mission not yet stepped, the base at (1, 2) heading 0 and then pi/2") {
    ConsoleSnapshot ahead;
    ConsoleSnapshot left;
    in.base.position = Vec2(1.0, 2.0);
    fill_from_mission(mission, in, out, ahead);
    in.base.heading = kPi / 2.0;
    fill_from_mission(mission, in, out, left);
    THEN("the base is odometry and the phase idle") {
      CHECK(ahead.phase == MissionPhase::kIdle);
      CHECK(ahead.base_valid);
      CHECK(ahead.base_position.x() == Approx(1.0));
      CHECK(ahead.base_position.y() == Approx(2.0));
      CHECK(ahead.current_fiducial == -1);
    }
    THEN("the tool point turns with the base: (gx, gy) -> (-gy, gx) about it") {
      REQUIRE(ahead.tool_valid);
      REQUIRE(left.tool_valid);
      const Vec2 g = ahead.tool_point - Vec2(1.0, 2.0);
      const Vec2 turned = left.tool_point - Vec2(1.0, 2.0);
      CHECK(g.norm() > 0.05);  // the arm's mount and links put the tool off the base centre
      CHECK(turned.x() == Approx(-g.y()).margin(1e-12));
      CHECK(turned.y() == Approx(g.x()).margin(1e-12));
    }
  }
  GIVEN("the arm unknown") {
    in.arm.valid = false;
    ConsoleSnapshot s;
    fill_from_mission(mission, in, out, s);
    THEN("there is no tool point") { CHECK_FALSE(s.tool_valid); }
  }
  WHEN("the mission takes its first step") {
    mission.step(in, out);
    ConsoleSnapshot s;
    fill_from_mission(mission, in, out, s);
    THEN("the run shows as started, at the configured method and speed, on fiducial 1") {
      CHECK(s.phase == MissionPhase::kRunning);
      CHECK(s.method == config.method);
      CHECK(s.commanded_speed == Approx(0.015));
      REQUIRE(s.fiducials.size() == 6);
      CHECK(s.fiducials[2].x() == Approx(1.37));
      CHECK(s.fiducials[2].y() == Approx(0.37));
      CHECK(s.records.size() == 6);
      CHECK(s.current_fiducial == 0);
      REQUIRE_FALSE(s.events.empty());
      CHECK(s.events[0].kind == EventKind::kRunStarted);
    }
  }
}
