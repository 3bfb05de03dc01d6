// What a simulated run reports of the world's hidden truth, for reading its misses: each tube's
// lean, and the error its search had to cover. Checked against the world's own draws and the
// plate rotation's closed form, not against the code that reports them.

#include <catch2/catch.hpp>
#include <cmath>

#include "simulation/experiment/mission_from_scenario.hpp"
#include "simulation/experiment/mission_run.hpp"
#include "simulation/world/cyton_tool_kinematics.hpp"
#include "simulation/world/scenario.hpp"
#include "simulation/world/world.hpp"

using fidseek::mission::SearchMethod;

namespace {

fidseek::sim::RunResult run(const fidseek::sim::Scenario& scenario, double speed,
                            std::uint64_t seed) {
  fidseek::sim::RunSpec spec;
  spec.method = SearchMethod::kBayesian;
  spec.speed = speed;
  spec.seed = seed;
  return fidseek::sim::run_mission(scenario, spec, fidseek::sim::scenario_reach(scenario), {});
}

}  // namespace

SCENARIO("a run reports each tube's lean from the plate's roll and pitch") {
  // world.cpp: the plate turns by R = Ry(pitch) Rx(roll), so an upright tube's axis becomes
  // R z = (sin p cos r, -sin r, cos p cos r): lean (tan p, -tan r / cos p).
  fidseek::sim::Scenario scenario = fidseek::sim::paper_scenario();
  scenario.world.artifact_roll = 0.03;
  scenario.world.artifact_pitch = -0.05;
  const fidseek::sim::RunResult result = run(scenario, 0.03, 5);
  REQUIRE(result.fiducials.size() == 6);
  for (const fidseek::sim::FiducialOutcome& f : result.fiducials) {
    CHECK(f.tube_lean.x() == Approx(std::tan(-0.05)).margin(1e-12));
    CHECK(f.tube_lean.y() == Approx(-std::tan(0.03) / std::cos(-0.05)).margin(1e-12));
    CHECK(std::tan(f.tube_tilt) == Approx(f.tube_lean.norm()).margin(1e-12));
  }
}

SCENARIO("the first search's reported error is the start fixture's error the world drew") {
  // Only the start position is wrong (2 cm per axis, so the approach misses and a search
  // begins); the arm's zeros are exact. Before the first hit the bayesian filter believes the
  // nominal start moved at the commanded speed from t = 0; the base reaches that speed after a
  // ramp at its acceleration a, v^2 / (2 a) behind. The fiducial is then where the robot
  // believes it, less the drawn start error delta, plus that lag along the track (heading 0).
  fidseek::sim::Scenario scenario = fidseek::sim::paper_scenario();
  scenario.world.base_errors = fidseek::sim::BaseErrorModel{0.02, 0.0, 0.0, 0.0, 0.5, 0.0, 2.0};
  scenario.world.joint_offset_sigma = 0.0;
  const double speed = 0.02;
  int searched = 0;
  for (const std::uint64_t seed : {3ULL, 4ULL, 5ULL, 6ULL}) {
    const fidseek::sim::RunResult result = run(scenario, speed, seed);
    const fidseek::mission::MissionConfig config =
        fidseek::sim::mission_config_from_scenario(scenario, SearchMethod::kBayesian, speed, 1);
    const fidseek::sim::CytonToolKinematics kinematics(config.arm);
    const fidseek::sim::World world(scenario.world, kinematics, seed);
    const fidseek::Vec2 delta = world.base_run_errors().start_position_error;
    const double lag = speed * speed / (2.0 * scenario.world.base.acceleration);
    const fidseek::sim::FiducialOutcome& first = result.fiducials.front();
    INFO("seed " << seed << ", delta " << delta.transpose());
    if (!first.search_started) {
      CHECK(delta.norm() < 0.00535 + lag);  // found on the approach: it was inside the opening
      continue;
    }
    ++searched;
    CHECK(first.search_start_error.x() == Approx(lag - delta.x()).margin(2e-4));
    CHECK(first.search_start_error.y() == Approx(-delta.y()).margin(2e-4));
  }
  CHECK(searched >= 2);
}
