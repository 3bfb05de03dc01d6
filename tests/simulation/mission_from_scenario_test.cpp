// What the robot's estimator is told by a scenario (mission_from_scenario.cpp): figures a user
// could read off the data sheets, computed here by hand from paper.toml's collimator and beam.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "simulation/experiment/mission_from_scenario.hpp"
#include "simulation/world/scenario.hpp"

namespace fidseek::sim {
namespace {

SCENARIO("the bayesian filter's observation noise is where a hit puts the beam") {
  const Scenario s =
      load_scenario(std::string(FIDSEEK_SOURCE_DIR) + "/simulation/scenarios/paper.toml");
  const mission::MissionConfig c =
      mission_config_from_scenario(s, mission::SearchMethod::kBayesian, 0.02, 1);
  THEN("(R - r_b) / sqrt(2) per axis: (6.35 mm - 1 mm)^2 / 2 = 1.431125e-5 m^2") {
    CHECK(c.bayesian.filter.measurement_noise(0, 0) == Approx(1.431125e-5).epsilon(1e-9));
    CHECK(c.bayesian.filter.measurement_noise(1, 1) == Approx(1.431125e-5).epsilon(1e-9));
    CHECK(c.bayesian.filter.measurement_noise(0, 1) == 0.0);
  }
  THEN("the firmware's default is the same figure for the same tube") {
    CHECK(c.bayesian.filter.measurement_noise(0, 0) ==
          Approx(mission::BayesianConfig{}.filter.measurement_noise(0, 0)).epsilon(1e-9));
  }
  THEN("the paper's filter keeps the paper's Sigma_vv, 1.8e-4 m^2") {
    CHECK(c.filter.measurement_noise(0, 0) == Approx(1.8e-4));
  }
}

}  // namespace
}  // namespace fidseek::sim
