// The whole simulated mission with every noise source switched off: the robot's belief is
// exact, so each fiducial is found where the arm is first sent: on the approach, or at the
// latest by the search's first point (the spiral's first point is the expected position itself;
// the stochastic search's is the most likely cell, which contains it).

#include <catch2/catch.hpp>

#include "simulation/experiment/mission_run.hpp"
#include "simulation/world/scenario.hpp"

using fidseek::mission::FiducialState;
using fidseek::mission::SearchMethod;

SCENARIO("a mission with zero noise intercepts every fiducial at its first point") {
  fidseek::sim::Scenario scenario = fidseek::sim::paper_scenario();
  scenario.world.base_errors = fidseek::sim::BaseErrorModel{0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 2.0};
  scenario.world.joint_offset_sigma = 0.0;
  const fidseek::kinematics::ReachLimits reach = fidseek::sim::scenario_reach(scenario);
  for (const SearchMethod method : {SearchMethod::kSpiral, SearchMethod::kStochastic}) {
    for (const double speed : {0.01, 0.02, 0.03}) {
      fidseek::sim::RunSpec spec;
      spec.method = method;
      spec.speed = speed;
      spec.seed = 11;
      const fidseek::sim::RunResult result = fidseek::sim::run_mission(scenario, spec, reach);
      INFO(fidseek::mission::to_string(method) << " at " << speed << " m/s");
      REQUIRE(result.intercepted == 6);
      for (const fidseek::sim::FiducialOutcome& f : result.fiducials) {
        REQUIRE(f.record.state == FiducialState::kIntercepted);
        REQUIRE(f.record.points_tried <= 1);  // the approach or the first search point
        REQUIRE(f.record.plans <= 1);
        // The sensor fires as the beam enters the 12.7 mm opening (less the 1 mm beam radius).
        REQUIRE(f.true_miss_distance <= 0.00635);
      }
    }
  }
}
