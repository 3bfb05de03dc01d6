// The `bayesian` plan scores only the candidates whose mass bounds could still win; the
// exhaustive argmax (exhaustive_bayesian_plan.hpp) scores every candidate at every step. On
// beliefs the plan has never seen (random priors, headings, earlier misses, growth, aims) both
// must choose the same points in the same order.

#include "algorithms/common/random.hpp"
#include "algorithms/search/bayesian_search.hpp"
#include "algorithms/search/constant_speed_motion.hpp"
#include "tests/algorithms/search/exhaustive_bayesian_plan.hpp"

#include <catch2/catch.hpp>
#include <cstddef>
#include <memory>
#include <vector>

using fidseek::Mat2;
using fidseek::Vec2;
using fidseek::Xoshiro256StarStar;
using fidseek::search::BayesianPlan;
using fidseek::search::BayesianSearchParams;
using fidseek::search::BayesianSearchRequest;
using fidseek::search::BeliefGrid;
using fidseek::search::BeliefGridParams;
using fidseek::search::ConstantSpeedMotion;
using fidseek::search::ConstantSpeedParams;
using fidseek::search::SearchStatus;

namespace {

double between(Xoshiro256StarStar& rng, double low, double high) {
  return low + (high - low) * rng.uniform01();
}

Mat2 random_covariance(Xoshiro256StarStar& rng) {
  const double along = between(rng, 0.004, 0.025);
  const double across = between(rng, 0.002, 0.012);
  const double rho = between(rng, -0.6, 0.6);
  Mat2 cov;
  cov << along * along, rho * along * across, rho * along * across, across * across;
  return cov;
}

}  // namespace

SCENARIO("the bayesian plan chooses the exhaustive argmax's points") {
  constexpr int kCases = 400;
  Xoshiro256StarStar rng(20261221);
  ConstantSpeedParams tool;
  tool.speed = 0.25;
  tool.settle_time = 0.05;
  tool.reach_radius = 10.0;
  auto belief = std::make_unique<BeliefGrid<80>>();
  auto plan = std::make_unique<BayesianPlan<80, 32>>();
  int compared_points = 0;
  int swept_cases = 0;
  for (int n = 0; n < kCases; ++n) {
    const double heading = between(rng, -3.1, 3.1);
    const Mat2 cov = random_covariance(rng);
    BeliefGridParams grid;
    grid.tail_weight = between(rng, 0.0, 0.3);
    REQUIRE(belief->reset(cov, heading, grid) == SearchStatus::kOk);
    // Earlier misses make the belief irregular: ties of a symmetric prior would be broken by
    // index in both, and prove nothing.
    const int misses = static_cast<int>(between(rng, 0.0, 6.0));
    for (int m = 0; m < misses; ++m) {
      const Vec2 at(between(rng, -0.02, 0.02), between(rng, -0.01, 0.01));
      static_cast<void>(belief->observe_miss(at, 0.00535, 0.95));
    }
    BayesianSearchRequest request;
    request.base_mean = Vec2(0.5, 0.0);
    request.base_heading = heading;
    request.fiducial = Vec2(0.5, 0.34) + Vec2(between(rng, -0.01, 0.01), 0.0);
    request.tool_ground = fidseek::rotate(-heading, Vec2(0.0, 0.34));
    request.growth.pp = cov;
    const double v = between(rng, 0.0, 0.002);
    request.growth.vv = v * v * Mat2::Identity();
    request.growth.pv = between(rng, -0.5, 0.5) * v * std::sqrt(cov(0, 0)) * Mat2::Identity();
    request.growth.belief_tau = between(rng, 0.0, 10.0);
    request.tau = request.growth.belief_tau + between(rng, 0.0, 2.0);
    BayesianSearchParams params;
    params.max_points = 24;
    params.row_sweeps = rng.uniform01() < 0.75;
    params.growth_refresh = between(rng, 0.2, 1.5);
    swept_cases += params.row_sweeps ? 1 : 0;
    ConstantSpeedMotion model(tool);
    REQUIRE(fidseek::search::plan_bayesian_search(request, params, *belief, model, *plan) ==
            SearchStatus::kOk);
    const std::vector<Vec2> expected =
        fidseek::search::testing::exhaustive_bayesian_points(request, params, *belief);
    INFO("case " << n << ", row sweeps " << params.row_sweeps);
    REQUIRE(plan->point_errors.size() == expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      INFO("point " << k);
      CHECK(plan->point_errors[k].x() == expected[k].x());
      CHECK(plan->point_errors[k].y() == expected[k].y());
    }
    compared_points += static_cast<int>(expected.size());
  }
  CHECK(compared_points > kCases * 20);
  CHECK(swept_cases > kCases / 2);
}
