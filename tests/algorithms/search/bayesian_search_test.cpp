// The `bayesian` plan's greedy order against hand-computed cases (constant-speed tool model with
// a reach that holds every point), its move-time estimate, its search points, its refusals and
// the proof that planning does not allocate.

#include "algorithms/search/bayesian_search.hpp"
#include "algorithms/search/constant_speed_motion.hpp"
#include "tests/support/allocation_counter.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <memory>

using fidseek::Mat2;
using fidseek::Vec2;
using fidseek::search::BayesianPlan;
using fidseek::search::BayesianSearchParams;
using fidseek::search::BayesianSearchRequest;
using fidseek::search::BeliefGrid;
using fidseek::search::BeliefGridParams;
using fidseek::search::ConstantSpeedMotion;
using fidseek::search::ConstantSpeedParams;
using fidseek::search::SearchStatus;

namespace {

constexpr double kPi = 3.14159265358979323846;
using Plan = BayesianPlan<80, 32>;

ConstantSpeedMotion wide_reach_model() {
  ConstantSpeedParams p;
  p.start = Vec2(0.0, 0.34);
  p.speed = 0.25;
  p.settle_time = 0.05;
  p.reach_radius = 10.0;  // every point reachable: the order is the planner's alone
  return ConstantSpeedMotion(p);
}

// sigma = 10 mm per axis, no tail: 80 cells of min_cell = 1 mm, spanning +- 40 mm.
BeliefGrid<80> isotropic_prior(double heading) {
  BeliefGridParams p;
  p.tail_weight = 0.0;
  BeliefGrid<80> belief;
  REQUIRE(belief.reset(1e-4 * Mat2::Identity(), heading, p) == SearchStatus::kOk);
  return belief;
}

// Base expected at (0.5, 0), fiducial at (0.5, 0.34), the tool already aimed at it: its ground
// point in B is R(-theta) (p_i - b_hat), so the present aim covers e = 0.
BayesianSearchRequest aimed_request(double heading) {
  BayesianSearchRequest r;
  r.base_mean = Vec2(0.5, 0.0);
  r.base_heading = heading;
  r.fiducial = Vec2(0.5, 0.34);
  r.tool_ground = fidseek::rotate(-heading, r.fiducial - r.base_mean);
  return r;
}

}  // namespace

SCENARIO("the move-time estimate is a trapezoid plus settle") {
  // v = 0.25 m/s, a = 1 m/s^2, settle 0.05 s: v^2 / a = 0.0625 m.
  const BayesianSearchParams p;
  // d = 0.1 >= 0.0625: 0.05 + 0.1 / 0.25 + 0.25 / 1 = 0.7 s.
  CHECK(fidseek::search::estimated_move_time(0.1, p) == Approx(0.7));
  // d = 0.01 < 0.0625: 0.05 + 2 sqrt(0.01 / 1) = 0.25 s.
  CHECK(fidseek::search::estimated_move_time(0.01, p) == Approx(0.25));
  // At d = v^2 / a both forms give 0.05 + 0.5 = 0.55 s.
  CHECK(fidseek::search::estimated_move_time(0.0625, p) == Approx(0.55));
  CHECK(fidseek::search::estimated_move_time(0.0, p) == Approx(0.05));
}

SCENARIO("the first point is the aim's own hypothesis, the second a lattice neighbour") {
  GIVEN("an isotropic prior, no error growth, the tool aimed at e = 0") {
    const BeliefGrid<80> belief = isotropic_prior(0.0);
    const BayesianSearchRequest request = aimed_request(0.0);
    BayesianSearchParams params;  // c = 4.77 mm, p_d = 0.95
    params.max_points = 24;
    params.row_sweeps = false;  // points one at a time (the next scenario sweeps rows)
    ConstantSpeedMotion model = wide_reach_model();
    auto plan = std::make_unique<Plan>();
    REQUIRE(fidseek::search::plan_bayesian_search(request, params, belief, model, *plan) ==
            SearchStatus::kOk);
    REQUIRE(plan->point_errors.size() == 24);
    const double c = params.detection_radius;
    const double m0 = belief.disc_mass(Vec2::Zero(), c);
    THEN("point 0 is e = 0: the most mass and no travel") {
      CHECK(plan->point_errors[0].norm() < 1e-12);
      // s_0 = R(0) (p_i - b_hat - 0) = (0, 0.34).
      CHECK(plan->search_points[0].x() == Approx(0.0).margin(1e-12));
      CHECK(plan->search_points[0].y() == Approx(0.34));
    }
    THEN("its probability is p_d m_0 / Z, Z = 1, m_0 the mass of the disc's 76 cells") {
      // The cells are min_cell = 1 mm (6 sigma / 80 = 0.75 mm is finer), centres at +-0.5,
      // +-1.5, .. mm. Rows |w| = 0.5, 1.5, 2.5, 3.5, 4.5 mm hold |u| <= sqrt(4.77^2 - w^2) =
      // 4.74, 4.53, 4.06, 3.24, 1.58 mm: 10 + 10 + 8 + 6 + 4 cells, twice: 76 mm^2 against the
      // disc's pi 4.77^2 = 71.48 mm^2. The continuous disc holds 1 - exp(-4.77^2 / 200) =
      // 0.10753; scaled by 76 / 71.48: m_0 ~ 0.1143 (the extra cells lie at the rim, so a
      // little less). The grid spans +- 4 sigma, so the normaliser is ~1.
      CHECK(m0 == Approx(0.1143).epsilon(0.01));
      CHECK(plan->point_probability[0] == Approx(0.95 * m0));
    }
    THEN("point 1 is one of the six neighbours sqrt(3) c away, the most massive after the miss") {
      CHECK(plan->point_errors[1].norm() == Approx(std::sqrt(3.0) * c));
      // The belief if point 0 missed (unnormalised), Z = 1 - p_d m_0.
      BeliefGrid<80> missed = belief;
      const Mat2 identity = Mat2::Identity();
      missed.observe_miss_unnormalised(identity, Vec2::Zero(), c, 0.95);
      double best = 0.0;
      double least = 1.0;
      const double q = std::sqrt(3.0) * c;
      for (int k = 0; k < 6; ++k) {
        const double angle = k * kPi / 3.0;
        const double m = missed.disc_mass(Vec2(q * std::cos(angle), q * std::sin(angle)), c);
        best = std::max(best, m);
        least = std::min(least, m);
      }
      // The six are equal up to the square grid's 90-degree symmetry.
      CHECK(least / best > 0.97);
      CHECK(plan->point_probability[1] == Approx(0.95 * best / (1.0 - 0.95 * m0)));
      // e = 0 is not re-tested next: its mass is 0.05 m_0 over a 0.05 s settle, m_0 per
      // second, against ~0.67 m_0 over 0.05 + 2 sqrt(8.26 mm / 1 m/s^2) = 0.232 s, 2.9 m_0 per
      // second, for a neighbour.
      CHECK(plan->point_errors[1].norm() > 1e-6);
      CHECK(plan->point_errors[2].norm() > 1e-6);
    }
    THEN("with the base still, the retimed points are the search points") {
      REQUIRE(plan->retimed.points.size() == 24);
      for (std::size_t k = 0; k < 24; ++k) {
        CHECK(plan->retimed.points[k] == plan->search_points[k]);
      }
      // Tool start (0, 0.34) is point 0: just the 0.05 s settle.
      CHECK(plan->retimed.arrival_times[0] == Approx(0.05));
    }
    THEN("each probability is conditional on the misses before it, at most p_d") {
      // p_k = p_d m_k / Z_k with m_k <= Z_k (the disc's mass is part of what remains).
      for (const double p : plan->point_probability) {
        CHECK(p > 0.0);
        CHECK(p <= 0.95);
      }
    }
  }
}

SCENARIO("a move along a lattice row is scored and missed by every disc it passes") {
  GIVEN("an isotropic prior, no error growth, the tool aimed at e = 0, row sweeps on") {
    const BeliefGrid<80> belief = isotropic_prior(0.0);
    const BayesianSearchRequest request = aimed_request(0.0);
    const BayesianSearchParams params;
    REQUIRE(params.row_sweeps);
    ConstantSpeedMotion model = wide_reach_model();
    auto plan = std::make_unique<Plan>();
    REQUIRE(fidseek::search::plan_bayesian_search(request, params, belief, model, *plan) ==
            SearchStatus::kOk);
    const double c = params.detection_radius;
    const double q = std::sqrt(3.0) * c;
    // The belief if point 0 (e = 0) missed: the masses the planner holds for point 1.
    BeliefGrid<80> missed = belief;
    const Mat2 identity = Mat2::Identity();
    const double m0 = missed.observe_miss_unnormalised(identity, Vec2::Zero(), c, 0.95);
    const auto score = [&](const Vec2& end, int discs_passed) {
      // discs_passed > 0: a sweep along row 0 (the track, heading 0) from e = 0 through the
      // discs at q, 2q, .. to `end`; otherwise `end` alone.
      double m = 0.0;
      if (discs_passed > 0) {
        const double step = end.x() > 0.0 ? q : -q;
        for (int j = 1; j <= discs_passed; ++j) {
          m += missed.disc_mass(Vec2(j * step, 0.0), c);
        }
      } else {
        m = missed.disc_mass(end, c);
      }
      return m / fidseek::search::estimated_move_time(end.norm(), params);
    };
    THEN("point 0 is e = 0, as without sweeps") { CHECK(plan->point_errors[0].norm() < 1e-12); }
    THEN("point 1 is the best of the row's sweeps and the other rows' neighbours") {
      Vec2 expected = Vec2::Zero();
      double best = 0.0;
      for (int k = 1; k <= 8; ++k) {
        for (const double sign : {1.0, -1.0}) {
          const Vec2 end(sign * k * q, 0.0);
          if (score(end, k) > best) {
            best = score(end, k);
            expected = end;
          }
        }
      }
      for (const double angle : {kPi / 3.0, 2.0 * kPi / 3.0, 4.0 * kPi / 3.0, 5.0 * kPi / 3.0}) {
        const Vec2 end(q * std::cos(angle), q * std::sin(angle));
        if (score(end, 0) > best) {
          best = score(end, 0);
          expected = end;
        }
      }
      // Two discs for 0.05 + 2 sqrt(16.5 mm / 1 m/s^2) = 0.307 s beat one for 0.232 s: the
      // sweep is longer than one pitch.
      CHECK(std::abs(expected.y()) < 1e-12);
      CHECK(std::abs(expected.x()) > 1.5 * q);
      // The prior is symmetric, so the sweep to -x scores what the sweep to +x does; which of
      // the two wins is rounding. The plan's is one of them.
      const Vec2 chosen = plan->point_errors[1];
      CHECK(std::abs(chosen.y()) < 1e-12);
      CHECK(std::abs(std::abs(chosen.x()) - std::abs(expected.x())) < 1e-9);
      // Its probability is the end disc's, given the miss at point 0.
      CHECK(plan->point_probability[1] ==
            Approx(0.95 * missed.disc_mass(chosen, c) / (1.0 - 0.95 * m0)));
    }
    THEN("the discs the sweep passed are not planned again next") {
      const double step = plan->point_errors[1].x() > 0.0 ? q : -q;
      const int passed = static_cast<int>(std::lround(plan->point_errors[1].x() / step));
      for (int j = 1; j <= passed; ++j) {
        CHECK((plan->point_errors[2] - Vec2(j * step, 0.0)).norm() > 1e-6);
      }
    }
  }
}

SCENARIO("search points are the fiducial relative to the hypothesised base, in B") {
  GIVEN("a base heading 90 deg") {
    const double heading = 0.5 * kPi;
    const BeliefGrid<80> belief = isotropic_prior(heading);
    const BayesianSearchRequest request = aimed_request(heading);
    ConstantSpeedMotion model = wide_reach_model();
    auto plan = std::make_unique<Plan>();
    REQUIRE(fidseek::search::plan_bayesian_search(request, BayesianSearchParams(), belief, model,
                                                  *plan) == SearchStatus::kOk);
    THEN("s_k = R(-90 deg) (p_i - b_hat - e_k): (x, y) -> (y, -x)") {
      // p_i - b_hat = (0, 0.34); s_0 = R(-90)(0, 0.34) = (0.34, 0).
      CHECK(plan->search_points[0].x() == Approx(0.34));
      CHECK(plan->search_points[0].y() == Approx(0.0).margin(1e-12));
      const Vec2 e = plan->point_errors[1];
      const Vec2 rel(0.0 - e.x(), 0.34 - e.y());
      CHECK(plan->search_points[1].x() == Approx(rel.y()).margin(1e-12));
      CHECK(plan->search_points[1].y() == Approx(-rel.x()).margin(1e-12));
    }
  }
}

SCENARIO("bad parameters are refused") {
  const BeliefGrid<80> belief = isotropic_prior(0.0);
  const BayesianSearchRequest request = aimed_request(0.0);
  ConstantSpeedMotion model = wide_reach_model();
  auto plan = std::make_unique<Plan>();
  const auto status = [&](const BayesianSearchParams& p) {
    return fidseek::search::plan_bayesian_search(request, p, belief, model, *plan);
  };
  BayesianSearchParams p;
  p.detection_probability = 0.0;
  CHECK(status(p) == SearchStatus::kInvalidParameters);
  p.detection_probability = 1.01;
  CHECK(status(p) == SearchStatus::kInvalidParameters);
  p = BayesianSearchParams();
  p.max_points = 0;
  CHECK(status(p) == SearchStatus::kInvalidParameters);
  p.max_points = 33;  // the plan holds 32
  CHECK(status(p) == SearchStatus::kInvalidParameters);
  p.max_points = 32;
  CHECK(status(p) == SearchStatus::kOk);
  CHECK(plan->search_points.size() == 32);
  // No settle: a point at the present aim would take no time and score m / 0.
  p.settle_time = 0.0;
  CHECK(status(p) == SearchStatus::kInvalidParameters);
  p.settle_time = 0.05;
  // A refusal leaves no plan behind.
  p.detection_radius = -1.0;
  CHECK(status(p) == SearchStatus::kInvalidParameters);
  CHECK(plan->search_points.empty());
  CHECK(plan->retimed.points.empty());
  BayesianSearchRequest nan = request;
  nan.fiducial.x() = std::nan("");
  CHECK(fidseek::search::plan_bayesian_search(nan, BayesianSearchParams(), belief, model, *plan) ==
        SearchStatus::kNotFinite);
}

SCENARIO("a bayesian plan does not allocate") {
  // A moving base and a growing error, so the refresh through G(tau) runs too.
  BeliefGrid<80> belief;
  Mat2 cov;
  cov << 4e-4, 0.0, 0.0, 8.1e-5;
  REQUIRE(belief.reset(cov, 0.0, BeliefGridParams()) == SearchStatus::kOk);
  BayesianSearchRequest request = aimed_request(0.0);
  request.base_velocity = Vec2(0.03, 0.0);
  request.growth.pp = cov;
  request.growth.vv = 1e-6 * Mat2::Identity();
  request.growth.belief_tau = 1.0;
  request.tau = 1.0;
  BayesianSearchParams params;
  params.growth_refresh = 0.2;
  params.max_points = 24;
  ConstantSpeedMotion model = wide_reach_model();
  auto plan = std::make_unique<Plan>();
  SearchStatus result = SearchStatus::kInvalidParameters;
  const std::size_t allocations = fidseek::test::count_allocations([&] {
    result = fidseek::search::plan_bayesian_search(request, params, belief, model, *plan);
  });
  CHECK(result == SearchStatus::kOk);
  CHECK(plan->retimed.points.size() == 24);
  CHECK(allocations == 0);
}
