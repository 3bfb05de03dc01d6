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
      const fidseek::Vec3 axis = world.tubes()[i].world_to_tube.row(2).transpose();
      for (const double e : {std::atan(leans[i].x()) - std::atan2(axis.x(), axis.z()),
                             std::atan(leans[i].y()) - std::atan2(axis.y(), axis.z())}) {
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
  // The paper's world with tubes leaning 8.6 deg per axis (12 deg on average, past the 8.2 deg
  // a tool-down beam sees): the same worlds, surveyed exactly (prior sigma 1 deg) or not.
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
