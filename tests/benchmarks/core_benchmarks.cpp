// Fixed-size core against the naive rendering of the same math (naive_reference.hpp).
// Run: fidseek_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include "algorithms/estimation/constant_velocity_filter.hpp"
#include "algorithms/search/bayesian_search.hpp"
#include "algorithms/search/bayesian_tilt_search.hpp"
#include "algorithms/search/search_plan.hpp"
#include "tests/benchmarks/benchmark_scenario.hpp"
#include "tests/benchmarks/naive_reference.hpp"

#include <benchmark/benchmark.h>
#include <memory>

namespace {

using fidseek::Vec2;
using fidseek::Xoshiro256StarStar;
namespace est = fidseek::estimation;
namespace search = fidseek::search;
namespace bench = fidseek::bench;

// One predict(dt) + update(z) of eq. 2-5; z alternates +/- 1 mm about the prediction so the
// filter stays in its steady state.
void BM_FilterPredictUpdate(benchmark::State& state) {
  est::ConstantVelocityFilter f(est::Vec4(0.0, 0.02, 0.0, 0.0),
                                est::Vec4(1e-5, 1e-6, 1e-5, 1e-6).asDiagonal().toDenseMatrix());
  double sign = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.predict(0.5));
    const Vec2 z = f.position() + Vec2(1e-3 * sign, -1e-3 * sign);
    benchmark::DoNotOptimize(f.update(z));
    benchmark::DoNotOptimize(f.state().data());
    sign = -sign;
  }
}
BENCHMARK(BM_FilterPredictUpdate);

void BM_FilterPredictUpdate_Naive(benchmark::State& state) {
  Eigen::VectorXd x0(4);
  x0 << 0.0, 0.02, 0.0, 0.0;
  Eigen::VectorXd p_diag(4);
  p_diag << 1e-5, 1e-6, 1e-5, 1e-6;
  bench::NaiveFilter f(x0, p_diag.asDiagonal());
  double sign = 1.0;
  Eigen::VectorXd z(2);
  for (auto _ : state) {
    f.predict(0.5);
    z << f.state()(0) + 1e-3 * sign, f.state()(2) - 1e-3 * sign;
    f.update(z);
    benchmark::DoNotOptimize(f.state().data());
    sign = -sign;
  }
}
BENCHMARK(BM_FilterPredictUpdate_Naive);

// 256 samples, discretise, order, relative to the base, compensate, 5 retiming iterations.
void BM_StochasticPlan(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  search::StochasticSearchRequest request;
  request.base_mean = s.base_mean;
  request.base_covariance = s.base_covariance;
  request.fiducial = s.fiducial;
  request.base_velocity = s.base_velocity;
  search::ConstantSpeedMotion model(bench::tool_model());
  Xoshiro256StarStar rng(1);
  search::StochasticPlan<256> plan;
  std::size_t cells = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    const search::SearchStatus status =
        search::plan_stochastic_search(request, search::StochasticSearchParams(), rng, model, plan);
    benchmark::DoNotOptimize(status);
    cells += plan.cells.size();
    points += plan.retimed.points.size();
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kAvgIterations);
  state.counters["points"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_StochasticPlan);

void BM_StochasticPlan_Naive(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  search::ConstantSpeedMotion model(bench::tool_model());
  Xoshiro256StarStar rng(1);
  std::size_t cells = 0;
  for (auto _ : state) {
    const bench::NaivePlan plan =
        bench::naive_stochastic_plan(s.base_mean, s.base_covariance, 0.0, s.fiducial,
                                     s.base_velocity, 256, 0.014, rng, model, 5);
    benchmark::DoNotOptimize(plan.points.data());
    cells += plan.cells.size();
  }
  state.counters["cells"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_StochasticPlan_Naive);

// The 34-point default spiral, compensated and retimed 5 times.
void BM_SpiralPlan(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  search::ConstantSpeedMotion model(bench::tool_model());
  search::SpiralPlan<64> plan;
  for (auto _ : state) {
    const search::SearchStatus status =
        search::plan_spiral_search(s.spiral_centre, s.base_velocity, search::SpiralParams(),
                                   search::RetimingParams(), model, plan);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(plan.retimed.points.data());
  }
}
BENCHMARK(BM_SpiralPlan);

void BM_SpiralPlan_Naive(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  search::ConstantSpeedMotion model(bench::tool_model());
  for (auto _ : state) {
    const bench::NaivePlan plan = bench::naive_spiral_plan(s.spiral_centre, s.base_velocity,
                                                           search::SpiralParams(), model, 5);
    benchmark::DoNotOptimize(plan.points.data());
  }
}
BENCHMARK(BM_SpiralPlan_Naive);

}  // namespace

namespace {

// The stochastic plan's stages on their own, to see where its time goes.
void BM_Stage_Sample256(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  const std::optional<fidseek::GaussianSampler2> sampler =
      fidseek::GaussianSampler2::make(s.base_mean, s.base_covariance);
  Xoshiro256StarStar rng(1);
  fidseek::FixedVector<Vec2, 256> samples;
  for (auto _ : state) {
    samples.clear();
    for (int k = 0; k < 256; ++k) {
      benchmark::DoNotOptimize(samples.push_back(sampler->sample(rng)));
    }
    benchmark::DoNotOptimize(samples.data());
  }
}
BENCHMARK(BM_Stage_Sample256);

void BM_Stage_Discretise256(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  const std::optional<fidseek::GaussianSampler2> sampler =
      fidseek::GaussianSampler2::make(s.base_mean, s.base_covariance);
  Xoshiro256StarStar rng(1);
  fidseek::FixedVector<Vec2, 256> samples;
  for (int k = 0; k < 256; ++k) {
    benchmark::DoNotOptimize(samples.push_back(sampler->sample(rng)));
  }
  fidseek::FixedVector<search::GridCell, 256> cells;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        search::discretise(samples, s.base_mean, s.base_covariance, 0.014, cells));
    benchmark::DoNotOptimize(cells.data());
  }
}
BENCHMARK(BM_Stage_Discretise256);

void BM_Stage_Retime(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  search::StochasticSearchRequest request;
  request.base_mean = s.base_mean;
  request.base_covariance = s.base_covariance;
  request.fiducial = s.fiducial;
  request.base_velocity = s.base_velocity;
  search::ConstantSpeedMotion model(bench::tool_model());
  Xoshiro256StarStar rng(1);
  search::StochasticPlan<256> plan;
  benchmark::DoNotOptimize(
      search::plan_stochastic_search(request, search::StochasticSearchParams(), rng, model, plan));
  search::RetimedPlan<256> retimed;
  for (auto _ : state) {
    benchmark::DoNotOptimize(search::retime(plan.search_points, s.base_velocity, model,
                                            search::RetimingParams(), retimed));
    benchmark::DoNotOptimize(retimed.points.data());
  }
  state.counters["points_in"] = static_cast<double>(plan.search_points.size());
}
BENCHMARK(BM_Stage_Retime);

}  // namespace

namespace {

namespace search_b = fidseek::search;

// The bayesian plan (bayesian_search.hpp) on the default 80-cell grid, plan capacity 32, over a
// prior like the hard world's first fiducial (sigma 20 mm along the track, 9 mm across) whose
// error grows as in a hard.toml mission (benchmark_scenario.hpp), the tool aimed at the
// fiducial's expected offset, the constant-speed tool model. The argument is the plan's points:
// 8 the default, 24 the earlier default.
void BM_BayesianPlan(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  search_b::BeliefGrid<search_b::kBayesianGridSide> belief;
  if (belief.reset(bench::bayesian_prior(), 0.0, search_b::BeliefGridParams()) !=
      search_b::SearchStatus::kOk) {
    state.SkipWithError("belief reset failed");
    return;
  }
  search_b::BayesianSearchRequest request;
  request.base_mean = s.base_mean;
  request.fiducial = s.fiducial;
  request.base_velocity = s.base_velocity;
  request.tool_ground = s.fiducial - s.base_mean;
  request.growth = bench::bayesian_growth();
  request.tau = request.growth.belief_tau;
  search_b::BayesianSearchParams params;
  params.max_points = static_cast<std::size_t>(state.range(0));
  search_b::ConstantSpeedMotion model(bench::tool_model());
  auto plan = std::make_unique<search_b::BayesianPlan<search_b::kBayesianGridSide, 32>>();
  std::size_t points = 0;
  for (auto _ : state) {
    const search_b::SearchStatus status =
        search_b::plan_bayesian_search(request, params, belief, model, *plan);
    if (status != search_b::SearchStatus::kOk) {
      state.SkipWithError(search_b::to_string(status));
      break;
    }
    points += plan->retimed.points.size();
    benchmark::DoNotOptimize(plan->retimed.arrival_times.data());
  }
  state.counters["points"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_BayesianPlan)->Arg(8)->Arg(24)->Unit(benchmark::kMicrosecond);

// The bayesian-6dof plan (bayesian_tilt_search.hpp): the same prior and model as
// BM_BayesianPlan times the robot's lean prior (3.2 deg per axis, 7 x 7 classes), 25 candidate
// leans, 8 points. Zero allocations while planning: tilt_search_test.cpp.
void BM_BayesianTiltPlan(benchmark::State& state) {
  const bench::Scenario s = bench::make_scenario();
  using Belief = search_b::TiltBelief<search_b::kTiltGridSide, search_b::kTiltLeanSide>;
  auto belief = std::make_unique<Belief>();
  const fidseek::Mat2 prior = Vec2(0.020 * 0.020, 0.009 * 0.009).asDiagonal().toDenseMatrix();
  search_b::LeanPrior lean;
  lean.sigma = 0.056;
  if (belief->reset(prior, 0.0, search_b::BeliefGridParams(), lean) !=
      search_b::SearchStatus::kOk) {
    state.SkipWithError("belief reset failed");
    return;
  }
  search_b::BayesianTiltSearchRequest request;
  request.position.base_mean = s.base_mean;
  request.position.fiducial = s.fiducial;
  request.position.base_velocity = s.base_velocity;
  request.position.tool_ground = s.fiducial - s.base_mean;
  search_b::BayesianTiltSearchParams params;  // 8 points, 25 leans
  search_b::ConstantSpeedMotion model(bench::tool_model());
  auto plan = std::make_unique<
      search_b::BayesianTiltPlan<search_b::kTiltGridSide, search_b::kTiltLeanSide, 32>>();
  std::size_t points = 0;
  for (auto _ : state) {
    const search_b::SearchStatus status =
        search_b::plan_bayesian_tilt_search(request, params, *belief, model, *plan);
    if (status != search_b::SearchStatus::kOk) {
      state.SkipWithError(search_b::to_string(status));
      break;
    }
    points += plan->retimed.points.size();
    benchmark::DoNotOptimize(plan->retimed.arrival_times.data());
  }
  state.counters["points"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_BayesianTiltPlan)->Unit(benchmark::kMicrosecond);

}  // namespace
