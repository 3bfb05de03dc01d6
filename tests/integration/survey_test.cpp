// An artifact whose tubes' leans were surveyed (scenario [survey], mission TiltConfig::
// tube_leans): what the simulated survey tells the robot, checked against the plate
// rotation's closed form and the stated error size, and what the 6DOF search does with it.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>

#include "simulation/experiment/mission_from_scenario.hpp"
#include "simulation/experiment/mission_run.hpp"
#include "simulation/world/cyton_tool_kinematics.hpp"
#include "simulation/world/scenario.hpp"
#include "simulation/world/world.hpp"

using fidseek::mission::SearchMethod;

namespace {

struct Built {
  fidseek::mission::MissionConfig config;
  fidseek::sim::CytonToolKinematics kinematics;
  explicit Built(const fidseek::sim::Scenario& s)
      : config(fidseek::sim::mission_config_from_scenario(s, SearchMethod::kBayesian6dof, 0.02, 1)),
        kinematics(config.arm) {}
};

int found(const fidseek::sim::Scenario& scenario, std::uint64_t seed) {
  fidseek::sim::RunSpec spec;
  spec.method = SearchMethod::kBayesian6dof;
  spec.speed = 0.03;
  spec.seed = seed;
  return fidseek::sim::run_mission(scenario, spec, fidseek::sim::scenario_reach(scenario), {})
      .intercepted;
}

}  // namespace

SCENARIO("an exact survey reports each tube's lean as the plate's rotation gives it") {
  // world.cpp: the plate turns by Ry(pitch) Rx(roll), so an upright tube's axis is
  // (sin p cos r, -sin r, cos p cos r): lean angles atan2(a_x, a_z) = p and
  // atan2(a_y, a_z) = atan(-tan r / cos p), whose tangents the mission takes.
  fidseek::sim::Scenario scenario = fidseek::sim::paper_scenario();
  scenario.world.artifact_roll = 0.03;
  scenario.world.artifact_pitch = -0.05;
  scenario.survey.surveyed = true;
  const Built built(scenario);
  const fidseek::sim::World world(scenario.world, built.kinematics, 7);
  const auto leans = fidseek::sim::surveyed_leans(world, scenario.survey, 7);
  REQUIRE(leans.size() == 6);
  for (const fidseek::Vec2& lean : leans) {
    CHECK(lean.x() == Approx(std::tan(-0.05)).margin(1e-12));
    CHECK(lean.y() == Approx(-std::tan(0.03) / std::cos(-0.05)).margin(1e-12));
  }
}

SCENARIO("a survey's error has the size the scenario states, about the tubes' true leans") {
  fidseek::sim::Scenario scenario = fidseek::sim::paper_scenario();
  scenario.world.tube_tilt_sigma = 0.05;
  scenario.survey.surveyed = true;
  scenario.survey.lean_error_sigma = 0.02;
  const Built built(scenario);
  // 200 worlds x 6 tubes x 2 axes: the sample sd's relative standard error is 1 / sqrt(2 n)
  // = 1.4 %, the mean's 0.02 / sqrt(n) = 0.29 mrad; the bounds are 4 of them.
  double sum = 0.0;
  double sum2 = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const fidseek::sim::World world(scenario.world, built.kinematics, seed);
    const auto leans = fidseek::sim::surveyed_leans(world, scenario.survey, seed);
    REQUIRE(leans.size() == world.tubes().size());
    for (std::size_t i = 0; i < leans.size(); ++i) {
      const fidseek::Vec2 truth = world.tubes()[i].lean();  // checked by the closed form above
      for (const double e : {std::atan(leans[i].x()) - std::atan(truth.x()),
                             std::atan(leans[i].y()) - std::atan(truth.y())}) {
        sum += e;
        sum2 += e * e;
        ++n;
      }
    }
  }
  const double mean = sum / n;
  const double sd = std::sqrt((sum2 - n * mean * mean) / (n - 1));
  CHECK(std::abs(mean) < 4.0 * 0.02 / std::sqrt(static_cast<double>(n)));
  CHECK(sd == Approx(0.02).epsilon(4.0 / std::sqrt(2.0 * n)));
}

SCENARIO("told the tubes' leans, bayesian-6dof finds tubes a tool-down beam cannot see") {
  // The paper's world with tubes leaning 8.6 deg per axis (10.8 deg on average, past the 8.2
  // deg a tool-down beam sees): the same worlds, surveyed exactly (prior sigma 1 deg) or not.
  fidseek::sim::Scenario blind = fidseek::sim::paper_scenario();
  blind.world.tube_tilt_sigma = 0.15;
  fidseek::sim::Scenario surveyed = blind;
  surveyed.survey.surveyed = true;
  surveyed.robot.tube_tilt_sigma = 0.0175;
  int without = 0;
  int with = 0;
  double steepest = 0.0;
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    without += found(blind, seed);
    with += found(surveyed, seed);
    const Built built(blind);
    const fidseek::sim::World world(blind.world, built.kinematics, seed);
    for (const auto& tube : world.tubes()) {
      steepest = std::max(steepest, std::acos(tube.world_to_tube(2, 2)));
    }
  }
  INFO("found " << with << " surveyed, " << without << " not, of 18");
  CHECK(steepest > 0.3);  // 17 deg: these worlds hold tubes no lean prior of 3.2 deg reaches
  CHECK(with == 18);
  CHECK(with >= without + 6);
}

SCENARIO("the surveyed scenario's worlds are the tilted scenario's, seed for seed") {
  // The README pairs surveyed.toml with tilted.toml run for run: only what the robot is told
  // may differ.
  const fidseek::sim::Scenario tilted =
      fidseek::sim::load_scenario(FIDSEEK_SOURCE_DIR "/simulation/scenarios/tilted.toml");
  const fidseek::sim::Scenario surveyed =
      fidseek::sim::load_scenario(FIDSEEK_SOURCE_DIR "/simulation/scenarios/surveyed.toml");
  REQUIRE(surveyed.survey.surveyed);
  REQUIRE_FALSE(tilted.survey.surveyed);
  const Built a(tilted);
  const Built b(surveyed);
  for (const std::uint64_t seed : {11ULL, 12ULL}) {
    const fidseek::sim::World w1(tilted.world, a.kinematics, seed);
    const fidseek::sim::World w2(surveyed.world, b.kinematics, seed);
    REQUIRE(w1.tubes().size() == w2.tubes().size());
    for (std::size_t i = 0; i < w1.tubes().size(); ++i) {
      CHECK(w1.tubes()[i].reflector == w2.tubes()[i].reflector);
      CHECK(w1.tubes()[i].world_to_tube == w2.tubes()[i].world_to_tube);
    }
    CHECK(w1.joint_offsets() == w2.joint_offsets());
    CHECK(w1.base_run_errors().start_position_error == w2.base_run_errors().start_position_error);
    CHECK(w1.base_run_errors().speed_scale_error == w2.base_run_errors().speed_scale_error);
  }
  // What the robot is told: the same, but for the lean prior's sigma.
  CHECK(surveyed.robot.tube_tilt_sigma < tilted.robot.tube_tilt_sigma);
  CHECK(surveyed.robot.speed_scale_sigma == tilted.robot.speed_scale_sigma);
  CHECK(surveyed.robot.aim_sigma == tilted.robot.aim_sigma);
}
