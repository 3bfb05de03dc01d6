// The plan facades end to end, and the proof that a full plan does not allocate.

#include "algorithms/search/search_plan.hpp"
#include "algorithms/estimation/constant_velocity_filter.hpp"
#include "algorithms/search/constant_speed_motion.hpp"
#include "tests/support/allocation_counter.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using fidseek::Mat2;
using fidseek::Vec2;
using fidseek::Xoshiro256StarStar;
using fidseek::search::ConstantSpeedMotion;
using fidseek::search::ConstantSpeedParams;
using fidseek::search::SearchStatus;
using fidseek::search::SpiralParams;
using fidseek::search::SpiralPlan;
using fidseek::search::StochasticPlan;
using fidseek::search::StochasticSearchParams;
using fidseek::search::StochasticSearchRequest;

namespace {

constexpr double kPi = 3.14159265358979323846;

ConstantSpeedMotion arm_model() {
  ConstantSpeedParams p;
  p.start = Vec2(0.3, 0.0);
  p.speed = 0.4;  // Cyton tool at ~1 rad/s joint speed and ~0.4 m lever
  p.settle_time = 0.2;
  p.reach_centre = Vec2::Zero();
  p.reach_radius = 0.45;
  return ConstantSpeedMotion(p);
}

}  // namespace

SCENARIO("a stochastic plan with a tight prior is one cell at the expected fiducial offset") {
  // sigma = 1 mm per axis, so a draw leaves the mean's cell (|offset| > gamma / 2 = 7 mm) with
  // probability ~2.6e-12 per axis: all 256 samples share cell (0, 0).
  GIVEN("the base expected at (0.64, 0.02), fiducial at (0.94, 0.34), stationary base") {
    StochasticSearchRequest request;
    request.base_mean = Vec2(0.64, 0.02);
    request.base_covariance = 1e-6 * Mat2::Identity();
    request.fiducial = Vec2(0.94, 0.34);
    ConstantSpeedMotion model = arm_model();
    Xoshiro256StarStar rng(1);
    StochasticPlan<256> plan;
    WHEN("the heading is 0") {
      REQUIRE(fidseek::search::plan_stochastic_search(request, StochasticSearchParams(), rng, model,
                                                      plan) == SearchStatus::kOk);
      THEN("the one search point is p - mean = (0.30, 0.32)") {
        CHECK(plan.samples.size() == 256);
        REQUIRE(plan.cells.size() == 1);
        CHECK(plan.cells[0].count == 256);
        REQUIRE(plan.retimed.points.size() == 1);
        CHECK(plan.retimed.points[0].x() == Approx(0.30));
        CHECK(plan.retimed.points[0].y() == Approx(0.32));
        // From the tool start (0.3, 0): 0.32 m at 0.4 m/s plus 0.2 s settle.
        CHECK(plan.retimed.arrival_times[0] == Approx(0.32 / 0.4 + 0.2));
      }
    }
    WHEN("the heading is pi/2 (base x along world y)") {
      request.base_heading = kPi / 2.0;
      REQUIRE(fidseek::search::plan_stochastic_search(request, StochasticSearchParams(), rng, model,
                                                      plan) == SearchStatus::kOk);
      THEN("the offset (0.30, 0.32) in W is (0.32, -0.30) in B") {
        REQUIRE(plan.retimed.points.size() == 1);
        CHECK(plan.retimed.points[0].x() == Approx(0.32));
        CHECK(plan.retimed.points[0].y() == Approx(-0.30));
      }
    }
  }
}

SCENARIO("a stochastic plan from the filter's predicted marginal is complete and reproducible") {
  // The paper's setting: start-pose sigma 3.3 mm, base at 2 cm/s, predicted 15 s ahead.
  using fidseek::estimation::ConstantVelocityFilter;
  using fidseek::estimation::Mat4;
  using fidseek::estimation::Vec4;
  const double var = 3.3e-3 * 3.3e-3;
  ConstantVelocityFilter filter(Vec4(0.0, 0.02, 0.0, 0.0),
                                Vec4(var, 1e-6, var, 1e-6).asDiagonal().toDenseMatrix());
  REQUIRE(filter.predict(15.0) == fidseek::estimation::FilterStatus::kOk);
  const auto marginal = filter.position_marginal();
  StochasticSearchRequest request;
  request.base_mean = marginal.mean;
  request.base_covariance = marginal.covariance;
  request.fiducial = Vec2(0.60, 0.34);
  request.base_velocity = Vec2(0.02, 0.0);
  ConstantSpeedMotion model = arm_model();
  StochasticPlan<256> a;
  StochasticPlan<256> b;
  StochasticPlan<256> c;
  Xoshiro256StarStar rng_a(77);
  Xoshiro256StarStar rng_b(77);
  Xoshiro256StarStar rng_c(78);
  REQUIRE(fidseek::search::plan_stochastic_search(request, StochasticSearchParams(), rng_a, model,
                                                  a) == SearchStatus::kOk);
  REQUIRE(fidseek::search::plan_stochastic_search(request, StochasticSearchParams(), rng_b, model,
                                                  b) == SearchStatus::kOk);
  REQUIRE(fidseek::search::plan_stochastic_search(request, StochasticSearchParams(), rng_c, model,
                                                  c) == SearchStatus::kOk);
  THEN("every sample is in a cell and every cell is planned or dropped") {
    std::size_t total = 0;
    for (const auto& cell : a.cells) {
      total += cell.count;
    }
    CHECK(total == 256);
    CHECK(a.retimed.points.size() + a.retimed.dropped.size() == a.cells.size());
    CHECK(a.retimed.iteration_rmse.size() == 5);
    CHECK(a.retimed.iteration_rmse[4] < 1e-6);
  }
  THEN("the same seed gives the same plan, another seed another one") {
    REQUIRE(a.retimed.points.size() == b.retimed.points.size());
    int differing = 0;
    for (std::size_t k = 0; k < a.retimed.points.size(); ++k) {
      differing += a.retimed.points[k] == b.retimed.points[k] ? 0 : 1;
    }
    CHECK(differing == 0);
    int same_samples = 0;
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      same_samples += a.samples[k] == c.samples[k] ? 1 : 0;
    }
    CHECK(same_samples == 0);
  }
}

SCENARIO("a spiral plan with a stationary base is the spiral itself, timed by the model") {
  ConstantSpeedMotion model = arm_model();
  SpiralPlan<64> plan;
  const Vec2 centre(0.30, 0.20);  // 0.36 m + R = 0.40 m: all 34 points inside the 0.45 m reach
  REQUIRE(fidseek::search::plan_spiral_search(centre, Vec2::Zero(), SpiralParams(),
                                              fidseek::search::RetimingParams(), model,
                                              plan) == SearchStatus::kOk);
  REQUIRE(plan.retimed.points.size() == 34);
  CHECK(plan.retimed.points[0] == centre);
  // First move: tool start (0.3, 0) to the centre, 0.20 m.
  CHECK(plan.retimed.arrival_times[0] == Approx(0.20 / 0.4 + 0.2));
  // Second move: centre to the k = 1 point, a dphi = 0.012 / 10 = 1.2 mm away.
  CHECK(plan.retimed.move_times[1] == Approx(0.0012 / 0.4 + 0.2));
  for (const double rmse : plan.retimed.iteration_rmse) {
    CHECK(rmse == 0.0);
  }
}

SCENARIO("bad plan requests are reported") {
  ConstantSpeedMotion model = arm_model();
  Xoshiro256StarStar rng(3);
  StochasticPlan<64> plan;
  StochasticSearchRequest request;
  request.base_covariance = 1e-5 * Mat2::Identity();
  StochasticSearchParams too_many;
  too_many.sample_count = 65;
  CHECK(fidseek::search::plan_stochastic_search(request, too_many, rng, model, plan) ==
        SearchStatus::kInvalidParameters);
  StochasticSearchParams params;
  params.sample_count = 64;
  request.base_covariance = Mat2::Zero();
  CHECK(fidseek::search::plan_stochastic_search(request, params, rng, model, plan) ==
        SearchStatus::kCovarianceNotPositive);
  request.base_covariance = 1e-5 * Mat2::Identity();
  request.fiducial = Vec2(5.0, 0.0);  // far out of the 0.45 m reach
  CHECK(fidseek::search::plan_stochastic_search(request, params, rng, model, plan) ==
        SearchStatus::kNoReachablePoint);
}

SCENARIO("a full stochastic plan and a spiral plan do not allocate") {
  StochasticSearchRequest request;
  request.base_mean = Vec2(0.30, 0.01);
  request.base_covariance << 2.2e-5, 3e-6, 3e-6, 2.2e-5;
  request.fiducial = Vec2(0.60, 0.34);
  request.base_velocity = Vec2(0.02, 0.0);
  ConstantSpeedMotion model = arm_model();
  Xoshiro256StarStar rng(2018);
  StochasticPlan<256> stochastic;
  SpiralPlan<64> spiral;
  SearchStatus stochastic_status = SearchStatus::kInvalidParameters;
  SearchStatus spiral_status = SearchStatus::kInvalidParameters;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    stochastic_status = fidseek::search::plan_stochastic_search(request, StochasticSearchParams(),
                                                                rng, model, stochastic);
    spiral_status =
        fidseek::search::plan_spiral_search(Vec2(0.30, 0.20), request.base_velocity, SpiralParams(),
                                            fidseek::search::RetimingParams(), model, spiral);
  });
  CHECK(stochastic_status == SearchStatus::kOk);
  CHECK(spiral_status == SearchStatus::kOk);
  CHECK(stochastic.retimed.points.size() > 1);
  CHECK(allocations == 0);
}

SCENARIO("every search status has a name") {
  CHECK(std::string(fidseek::search::to_string(SearchStatus::kOk)) == "ok");
  CHECK(std::string(fidseek::search::to_string(SearchStatus::kNoReachablePoint)) ==
        "no reachable point");
}
