// The whole simulated mission with every noise source switched off: the robot's belief is
// exact, so each fiducial is found where the arm is first sent: on the approach, or at the
// latest by the search's first point (the spiral's first point is the expected position itself;
// the bayesian search's is the most likely hypothesis next to the arm, the expected position;
// the stochastic search's, sampling the last update's covariance, is the most likely cell,
// which contains it).
//
// Not the stochastic search as the paper writes eq. 6 (the predicted covariance, the default):
// with the paper's Sigma_ww per prediction its samples spread over ~0.15 m, so its first cell
// is a coin toss among near-empty cells, and each hit's chord offset (up to the 5.35 mm
// detection radius across the motion) goes into the velocity almost whole; measured here it
// drifts 7 mm across the track by the sixth fiducial and misses two. paper_report.cpp reports
// that failure mode; this test pins the methods that must not have it.

#include <catch2/catch.hpp>

#include "simulation/experiment/mission_run.hpp"
#include "simulation/world/scenario.hpp"

using fidseek::mission::FiducialState;
using fidseek::mission::SamplingCovariance;
using fidseek::mission::SearchMethod;

SCENARIO("a mission with zero noise intercepts every fiducial at its first point") {
  fidseek::sim::Scenario scenario = fidseek::sim::paper_scenario();
  scenario.world.base_errors = fidseek::sim::BaseErrorModel{0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 2.0};
  scenario.world.joint_offset_sigma = 0.0;
  const fidseek::kinematics::ReachLimits reach = fidseek::sim::scenario_reach(scenario);
  for (const SearchMethod method : {SearchMethod::kSpiral, SearchMethod::kStochastic,
                                    SearchMethod::kBayesian, SearchMethod::kSpiralFilter}) {
    for (const double speed : {0.01, 0.02, 0.03}) {
      fidseek::sim::RunSpec spec;
      spec.method = method;
      spec.speed = speed;
      spec.seed = 11;
      fidseek::sim::RunOptions options;
      options.sampling = SamplingCovariance::kPosterior;  // the stochastic ablation, see above
      const fidseek::sim::RunResult result =
          fidseek::sim::run_mission(scenario, spec, reach, options);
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
