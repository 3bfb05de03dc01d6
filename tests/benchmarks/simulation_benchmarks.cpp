// Benchmarks of the pieces issue 3 sets targets for: one search plan with the kinematic motion
// planner (IK per point, 5 retiming iterations; target: median under 500 us) and the paper's
// whole simulated experiment (180 missions on both cores; target: under 10 s wall).

#include <benchmark/benchmark.h>
#include <memory>

#include "algorithms/kinematics/kinematic_motion_planner.hpp"
#include "algorithms/search/bayesian_search.hpp"
#include "algorithms/search/search_plan.hpp"
#include "simulation/experiment/sweep.hpp"
#include "simulation/world/scenario.hpp"
#include "tests/benchmarks/benchmark_scenario.hpp"

namespace {

using fidseek::Vec2;
namespace kin = fidseek::kinematics;
namespace search = fidseek::search;

// Fiducial 1 of the paper abeam of the arm: the base at x = 0.94 - 0.05, the fiducial 0.34 m to
// its left, the base predicted with sigma ~20 mm (the paper's per-step noise over 10 s).
search::StochasticSearchRequest abeam_request() {
  search::StochasticSearchRequest request;
  request.base_mean = Vec2(0.89, 0.0);
  request.base_covariance = 4.1e-4 * fidseek::Mat2::Identity();
  request.fiducial = Vec2(0.94, 0.34);
  request.base_velocity = Vec2(0.02, 0.0);
  return request;
}

kin::JointVector start_joints(const kin::KinematicMotionPlanner& planner) {
  const fidseek::Vec3 target =
      kin::base_to_arm(planner.ik().config().mount, fidseek::Vec3(0.05, 0.34, 0.10));
  return planner.ik().ready_seed(target);
}

// The planner as the mission configures it: refusing points outside the reach without IK.
kin::PlannerConfig mission_planner_config() {
  kin::PlannerConfig config;
  config.reach = kin::compute_reach(kin::ToolDownIk(kin::ArmConfig{}));
  return config;
}

void BM_StochasticPlan_KinematicPlanner(benchmark::State& state) {
  kin::KinematicMotionPlanner planner(kin::ArmConfig{}, mission_planner_config());
  planner.set_start(start_joints(planner));
  search::StochasticSearchParams params;  // 256 samples, gamma 14 mm, n_i = 5
  search::StochasticPlan<256> plan;
  std::size_t points = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    fidseek::Xoshiro256StarStar rng(seed++);
    const search::SearchStatus status =
        search::plan_stochastic_search(abeam_request(), params, rng, planner, plan);
    if (status != search::SearchStatus::kOk) {
      state.SkipWithError(search::to_string(status));
      break;
    }
    points += plan.retimed.points.size();
    benchmark::DoNotOptimize(plan.retimed.arrival_times.data());
  }
  state.counters["points_per_plan"] =
      benchmark::Counter(static_cast<double>(points) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_StochasticPlan_KinematicPlanner)->Unit(benchmark::kMicrosecond);

void BM_SpiralPlan_KinematicPlanner(benchmark::State& state) {
  kin::KinematicMotionPlanner planner(kin::ArmConfig{}, mission_planner_config());
  planner.set_start(start_joints(planner));
  search::SpiralPlan<64> plan;
  for (auto _ : state) {
    const search::SearchStatus status =
        search::plan_spiral_search(Vec2(0.05, 0.34), Vec2(0.02, 0.0), search::SpiralParams{},
                                   search::RetimingParams{}, planner, plan);
    if (status != search::SearchStatus::kOk) {
      state.SkipWithError(search::to_string(status));
      break;
    }
    benchmark::DoNotOptimize(plan.retimed.arrival_times.data());
  }
}
BENCHMARK(BM_SpiralPlan_KinematicPlanner)->Unit(benchmark::kMicrosecond);

void BM_PaperSweep(benchmark::State& state) {
  const fidseek::sim::Scenario scenario = fidseek::sim::paper_scenario();
  const fidseek::sim::SweepSpec spec = fidseek::sim::sweep_from_scenario(scenario);
  std::size_t missions = 0;
  for (auto _ : state) {
    const auto results = fidseek::sim::run_sweep(scenario, spec);
    missions = results.size();
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["missions"] = static_cast<double>(missions);
}
BENCHMARK(BM_PaperSweep)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

namespace {

namespace kin_b = fidseek::kinematics;
namespace search_b = fidseek::search;

// The bayesian plan (24 points, 80-cell grid) timed by the kinematic planner, on the abeam
// request of BM_StochasticPlan_KinematicPlanner with a prior like the hard world's first
// fiducial (sigma 20 mm along the track, 9 mm across), the tool aimed at the fiducial.
void BM_BayesianPlan_KinematicPlanner(benchmark::State& state) {
  kin_b::KinematicMotionPlanner planner(kin_b::ArmConfig{}, mission_planner_config());
  planner.set_start(start_joints(planner));
  search_b::BeliefGrid<search_b::kBayesianGridSide> belief;
  if (belief.reset(fidseek::bench::bayesian_prior(), 0.0, search_b::BeliefGridParams()) !=
      search_b::SearchStatus::kOk) {
    state.SkipWithError("belief reset failed");
    return;
  }
  search_b::BayesianSearchRequest request;
  request.base_mean = fidseek::Vec2(0.89, 0.0);
  request.fiducial = fidseek::Vec2(0.94, 0.34);
  request.base_velocity = fidseek::Vec2(0.02, 0.0);
  request.tool_ground = fidseek::Vec2(0.05, 0.34);
  request.growth = fidseek::bench::bayesian_growth();
  request.tau = request.growth.belief_tau;
  search_b::BayesianSearchParams params;
  auto plan = std::make_unique<search_b::BayesianPlan<search_b::kBayesianGridSide, 32>>();
  std::size_t points = 0;
  for (auto _ : state) {
    const search_b::SearchStatus status =
        search_b::plan_bayesian_search(request, params, belief, planner, *plan);
    if (status != search_b::SearchStatus::kOk) {
      state.SkipWithError(search_b::to_string(status));
      break;
    }
    points += plan->retimed.points.size();
    benchmark::DoNotOptimize(plan->retimed.arrival_times.data());
  }
  state.counters["points_per_plan"] =
      benchmark::Counter(static_cast<double>(points) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_BayesianPlan_KinematicPlanner)->Unit(benchmark::kMicrosecond);

}  // namespace
