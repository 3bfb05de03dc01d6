// The benchmarks compare like with like: the naive rendering computes what the core computes.
// (Two independent implementations agreeing is also a check on both.)

#include "tests/benchmarks/naive_reference.hpp"
#include "algorithms/estimation/constant_velocity_filter.hpp"
#include "algorithms/search/search_plan.hpp"
#include "tests/benchmarks/benchmark_scenario.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using fidseek::Vec2;
using fidseek::Xoshiro256StarStar;
namespace est = fidseek::estimation;
namespace search = fidseek::search;
namespace bench = fidseek::bench;

SCENARIO("the naive filter and the core filter agree over 1000 steps") {
  est::ConstantVelocityFilter f(est::Vec4(0.0, 0.02, 0.0, 0.0),
                                est::Vec4(1e-5, 1e-6, 1e-5, 1e-6).asDiagonal().toDenseMatrix());
  Eigen::VectorXd x0(4);
  x0 << 0.0, 0.02, 0.0, 0.0;
  Eigen::VectorXd p_diag(4);
  p_diag << 1e-5, 1e-6, 1e-5, 1e-6;
  bench::NaiveFilter g(x0, p_diag.asDiagonal());
  Xoshiro256StarStar rng(11);
  double worst_state = 0.0;
  double worst_cov = 0.0;
  double worst_nis = 0.0;
  int failures = 0;
  for (int k = 0; k < 1000; ++k) {
    const double dt = 2.0 * rng.uniform01();
    const Vec2 z =
        f.position() + 0.01 * Vec2(fidseek::standard_normal(rng), fidseek::standard_normal(rng));
    failures += f.predict(dt) == est::FilterStatus::kOk ? 0 : 1;
    failures += f.update(z) == est::FilterStatus::kOk ? 0 : 1;
    g.predict(dt);
    Eigen::VectorXd zd(2);
    zd << z.x(), z.y();
    g.update(zd);
    worst_state = std::max(worst_state, (f.state() - g.state()).cwiseAbs().maxCoeff());
    worst_cov = std::max(worst_cov, (f.covariance() - g.covariance()).cwiseAbs().maxCoeff());
    worst_nis = std::max(worst_nis, std::abs(f.last_innovation().normalised_squared - g.nis()));
  }
  CHECK(failures == 0);
  CHECK(worst_state < 1e-12);
  CHECK(worst_cov < 1e-12);
  CHECK(worst_nis < 1e-9);
}

SCENARIO("the naive stochastic and spiral plans equal the core's") {
  const bench::Scenario s = bench::make_scenario();
  search::ConstantSpeedMotion model(bench::tool_model());
  search::StochasticSearchRequest request;
  request.base_mean = s.base_mean;
  request.base_covariance = s.base_covariance;
  request.fiducial = s.fiducial;
  request.base_velocity = s.base_velocity;
  Xoshiro256StarStar rng_core(5);
  Xoshiro256StarStar rng_naive(5);
  search::StochasticPlan<256> core;
  REQUIRE(search::plan_stochastic_search(request, search::StochasticSearchParams(), rng_core, model,
                                         core) == search::SearchStatus::kOk);
  const bench::NaivePlan naive =
      bench::naive_stochastic_plan(s.base_mean, s.base_covariance, 0.0, s.fiducial, s.base_velocity,
                                   256, 0.014, rng_naive, model, 5);
  REQUIRE(core.cells.size() == naive.cells.size());
  int cell_mismatch = 0;
  for (std::size_t k = 0; k < core.cells.size(); ++k) {
    cell_mismatch +=
        (core.cells[k].ix == naive.cells[k].ix && core.cells[k].iy == naive.cells[k].iy &&
         core.cells[k].count == static_cast<std::size_t>(naive.cells[k].count))
            ? 0
            : 1;
  }
  CHECK(cell_mismatch == 0);
  REQUIRE(core.retimed.points.size() == naive.points.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < naive.points.size(); ++k) {
    worst = std::max(worst, (core.retimed.points[k] - naive.points[k]).norm());
    worst = std::max(worst, std::abs(core.retimed.arrival_times[k] - naive.arrival[k]));
  }
  CHECK(worst < 1e-12);

  search::SpiralPlan<64> spiral;
  REQUIRE(search::plan_spiral_search(s.spiral_centre, s.base_velocity, search::SpiralParams(),
                                     search::RetimingParams(), model,
                                     spiral) == search::SearchStatus::kOk);
  const bench::NaivePlan naive_spiral =
      bench::naive_spiral_plan(s.spiral_centre, s.base_velocity, search::SpiralParams(), model, 5);
  REQUIRE(spiral.retimed.points.size() == naive_spiral.points.size());
  double worst_spiral = 0.0;
  for (std::size_t k = 0; k < naive_spiral.points.size(); ++k) {
    worst_spiral =
        std::max(worst_spiral, (spiral.retimed.points[k] - naive_spiral.points[k]).norm());
  }
  CHECK(worst_spiral < 1e-12);
}
