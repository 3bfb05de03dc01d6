// Retiming (alg. 2) against closed-form fixed points of the constant-speed model.

#include "algorithms/search/iterative_retiming.hpp"
#include "algorithms/search/constant_speed_motion.hpp"
#include "algorithms/search/spiral.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using fidseek::FixedVector;
using fidseek::MoveTime;
using fidseek::Vec2;
using fidseek::search::ConstantSpeedMotion;
using fidseek::search::ConstantSpeedParams;
using fidseek::search::RetimedPlan;
using fidseek::search::RetimingParams;
using fidseek::search::SearchStatus;

namespace {

ConstantSpeedParams tool(double speed, double settle, double reach) {
  ConstantSpeedParams p;
  p.start = Vec2::Zero();
  p.speed = speed;
  p.settle_time = settle;
  p.reach_centre = Vec2::Zero();
  p.reach_radius = reach;
  return p;
}

template <std::size_t N>
FixedVector<Vec2, N> points_of(std::initializer_list<Vec2> list) {
  FixedVector<Vec2, N> out;
  for (const Vec2& v : list) {
    REQUIRE(out.push_back(v));
  }
  return out;
}

}  // namespace

SCENARIO("one point straight ahead converges to T = (d + c tau) / (c + u)") {
  // Tool at the origin, point at (d, 0), base forward at u. The compensated point is d - u T
  // ahead (positive here), reached after T = (d - u T) / c + tau, so T (1 + u / c) = d / c + tau.
  // Each pass maps T to (d - u T) / c + tau: a contraction by rho = u / c, so after the final
  // pass (delta^5) |T - T*| = rho^5 |T^0 - T*| with T^0 = d / c + tau.
  const double d = 0.05;
  const double u = 0.02;
  const double c = 0.3;
  const double tau = 0.5;
  const double rho = u / c;
  const double t_star = (d + c * tau) / (c + u);
  const double t0 = d / c + tau;
  const double time_bound = std::pow(rho, 5) * std::abs(t0 - t_star) + 1e-12;
  ConstantSpeedMotion model(tool(c, tau, 0.5));
  const auto points = points_of<4>({Vec2(d, 0.0)});
  RetimedPlan<4> plan;
  REQUIRE(fidseek::search::retime(points, Vec2(u, 0.0), model, RetimingParams(), plan) ==
          SearchStatus::kOk);
  REQUIRE(plan.points.size() == 1);
  CHECK(std::abs(plan.arrival_times[0] - t_star) <= time_bound);
  CHECK(plan.move_times[0] == plan.arrival_times[0]);
  // s_hat^5 was compensated with T^4: |x - (d - u T*)| = u rho^4 |T^0 - T*|.
  CHECK(std::abs(plan.points[0].x() - (d - u * t_star)) <=
        u * std::pow(rho, 4) * std::abs(t0 - t_star) + 1e-12);
  CHECK(plan.points[0].y() == 0.0);
  REQUIRE(plan.iteration_rmse.size() == 5);
  // First pass: the point moves by u T^0; then each pass by rho times the previous.
  CHECK(plan.iteration_rmse[0] == Approx(u * t0));
  for (std::size_t j = 1; j < 5; ++j) {
    CHECK(plan.iteration_rmse[j] == Approx(rho * plan.iteration_rmse[j - 1]).epsilon(1e-6));
  }
  // u T^0 rho^4 = 0.02 * 0.667 * 1.98e-5 = 2.6e-7 m.
  CHECK(plan.iteration_rmse[4] < 1e-6);
  CHECK(plan.residual_rmse < 1e-6);
}

SCENARIO("one point straight behind converges to T = (d + c tau) / (c - u)") {
  // Point at (-d, 0): the compensated point is -d - u T, reached after (d + u T) / c + tau.
  const double d = 0.05;
  const double u = 0.02;
  const double c = 0.3;
  const double tau = 0.5;
  const double rho = u / c;
  const double t_star = (d + c * tau) / (c - u);
  const double t0 = d / c + tau;
  ConstantSpeedMotion model(tool(c, tau, 0.5));
  const auto points = points_of<4>({Vec2(-d, 0.0)});
  RetimedPlan<4> plan;
  REQUIRE(fidseek::search::retime(points, Vec2(u, 0.0), model, RetimingParams(), plan) ==
          SearchStatus::kOk);
  REQUIRE(plan.points.size() == 1);
  CHECK(std::abs(plan.arrival_times[0] - t_star) <=
        std::pow(rho, 5) * std::abs(t0 - t_star) + 1e-12);
  CHECK(std::abs(plan.points[0].x() - (-d - u * t_star)) <=
        u * std::pow(rho, 4) * std::abs(t0 - t_star) + 1e-12);
  CHECK(plan.iteration_rmse[4] < 1e-6);
}

SCENARIO("a compensated spiral contracts each iteration by |v_b| / c towards its fixed point") {
  // 34 spiral points about (0.3, 0), base at (3, -1) cm/s, tool at 0.25 m/s: a demanding case.
  // Segment k joins s_hat_{k-1} and s_hat_k, whose difference is s_k - s_{k-1} - v_b delta_k,
  // so delta_k^j = |s_k - s_{k-1} - v_b delta_k^{j-1}| / c + tau: each segment's time is a
  // contraction by rho = |v_b| / c on its own. Hence, with D_k = sum_{m<=k} |delta^1_m -
  // delta^0_m| computed here from the definitions,
  //   iteration j+1 RMSE = |v_b| rms_k |T^j_k - T^{j-1}_k| <= |v_b| rho^{j-1} rms_k D_k,
  //   final point error |s_hat_k - (s_k - v_b T_k)| = |v_b| |T^5_k - T^4_k| <= |v_b| rho^4 D_k.
  const Vec2 v_b(0.03, -0.01);
  const double c = 0.25;
  const double tau = 0.2;
  const double speed = v_b.norm();
  const double rho = speed / c;
  FixedVector<Vec2, 64> spiral;
  REQUIRE(fidseek::search::spiral_points(Vec2(0.3, 0.0), fidseek::search::SpiralParams(), spiral) ==
          SearchStatus::kOk);
  ConstantSpeedMotion model(tool(c, tau, 1.0));
  RetimedPlan<64> plan;
  REQUIRE(fidseek::search::retime(spiral, v_b, model, RetimingParams(), plan) == SearchStatus::kOk);
  REQUIRE(plan.points.size() == spiral.size());
  CHECK(plan.dropped.empty());

  // delta^0 on the raw points, then s_hat^1 = s - v_b T^0 and delta^1 on those.
  const std::size_t n = spiral.size();
  double d_sq_sum = 0.0;
  double d_max = 0.0;
  {
    Vec2 prev_raw = Vec2::Zero();
    Vec2 prev_hat = Vec2::Zero();
    double t0 = 0.0;
    double d = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double delta0 = (spiral[k] - prev_raw).norm() / c + tau;
      prev_raw = spiral[k];
      t0 += delta0;
      const Vec2 hat = spiral[k] - v_b * t0;
      const double delta1 = (hat - prev_hat).norm() / c + tau;
      prev_hat = hat;
      d += std::abs(delta1 - delta0);
      d_sq_sum += d * d;
      d_max = std::max(d_max, d);
    }
  }
  const double rms_d = std::sqrt(d_sq_sum / static_cast<double>(n));
  REQUIRE(plan.iteration_rmse.size() == 5);
  for (std::size_t j = 1; j < 5; ++j) {
    // iteration_rmse[j] is iteration j + 1.
    CHECK(plan.iteration_rmse[j] <= speed * std::pow(rho, j - 1) * rms_d + 1e-12);
    CHECK(plan.iteration_rmse[j] < plan.iteration_rmse[j - 1]);
  }
  THEN("each point is compensated for its own arrival time, and the times are the model's") {
    // T_k = sum_{m<=k} (|p_m - p_{m-1}| / c + tau), p_{-1} = tool start, p_k = s_k - v_b T_k.
    double t = 0.0;
    Vec2 previous = Vec2::Zero();
    double worst_time = 0.0;
    double worst_point = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      t += (plan.points[k] - previous).norm() / c + tau;
      previous = plan.points[k];
      worst_time = std::max(worst_time, std::abs(plan.arrival_times[k] - t));
      worst_point = std::max(worst_point, (plan.points[k] - (spiral[k] - v_b * t)).norm());
    }
    CHECK(worst_time < 1e-9);
    CHECK(worst_point <= speed * std::pow(rho, 4) * d_max + 1e-12);
  }
}

SCENARIO("a spiral at 2 cm/s with a 0.4 m/s tool settles below 1e-6 m within five iterations") {
  FixedVector<Vec2, 64> spiral;
  REQUIRE(fidseek::search::spiral_points(Vec2(0.3, 0.0), fidseek::search::SpiralParams(), spiral) ==
          SearchStatus::kOk);
  ConstantSpeedMotion model(tool(0.4, 0.2, 1.0));
  RetimedPlan<64> plan;
  REQUIRE(fidseek::search::retime(spiral, Vec2(0.02, 0.0), model, RetimingParams(), plan) ==
          SearchStatus::kOk);
  REQUIRE(plan.iteration_rmse.size() == 5);
  CHECK(plan.iteration_rmse[4] < 1e-6);
}

SCENARIO("unreachable points are dropped and reported") {
  GIVEN("a stationary base and the middle of three points outside the 0.5 m reach") {
    const double c = 0.2;
    const double tau = 0.1;
    ConstantSpeedMotion model(tool(c, tau, 0.5));
    const auto points = points_of<4>({Vec2(0.1, 0.0), Vec2(0.9, 0.0), Vec2(0.2, 0.0)});
    RetimedPlan<4> plan;
    REQUIRE(fidseek::search::retime(points, Vec2::Zero(), model, RetimingParams(), plan) ==
            SearchStatus::kOk);
    THEN("the middle one is dropped and the third is timed from the first") {
      REQUIRE(plan.dropped.size() == 1);
      CHECK(plan.dropped[0] == 1);
      REQUIRE(plan.points.size() == 2);
      CHECK(plan.source_index[0] == 0);
      CHECK(plan.source_index[1] == 2);
      CHECK(plan.move_times[0] == Approx(0.1 / c + tau));
      CHECK(plan.move_times[1] == Approx(0.1 / c + tau));
      CHECK(plan.arrival_times[1] == Approx(2.0 * (0.1 / c + tau)));
      CHECK(plan.iteration_rmse[0] == 0.0);
    }
  }
  GIVEN("a point reachable as planned but carried out of reach by the base's motion") {
    // (-0.45, 0) with reach 0.5 m; the base moves forward at 0.1 m/s, so after T^0 =
    // 0.45 / 0.2 + 0.2 = 2.45 s the point is at -0.45 - 0.245 = -0.695 m: out of reach.
    ConstantSpeedMotion model(tool(0.2, 0.2, 0.5));
    const auto points = points_of<4>({Vec2(-0.45, 0.0)});
    RetimedPlan<4> plan;
    CHECK(fidseek::search::retime(points, Vec2(0.1, 0.0), model, RetimingParams(), plan) ==
          SearchStatus::kNoReachablePoint);
    REQUIRE(plan.dropped.size() == 1);
    CHECK(plan.dropped[0] == 0);
    CHECK(plan.points.empty());
    REQUIRE(plan.iteration_rmse.size() == 5);
    CHECK(plan.iteration_rmse[0] == Approx(0.245));
  }
}

SCENARIO("zero iterations time the uncompensated points") {
  ConstantSpeedMotion model(tool(0.2, 0.1, 0.5));
  const auto points = points_of<4>({Vec2(0.1, 0.0)});
  RetimedPlan<4> plan;
  RetimingParams params;
  params.iterations = 0;
  REQUIRE(fidseek::search::retime(points, Vec2(0.02, 0.0), model, params, plan) ==
          SearchStatus::kOk);
  CHECK(plan.points[0].x() == 0.1);
  CHECK(plan.arrival_times[0] == Approx(0.1 / 0.2 + 0.1));
  CHECK(plan.iteration_rmse.empty());
  // The uncompensated point is off its fixed point by u T = 0.02 * 0.6.
  CHECK(plan.residual_rmse == Approx(0.02 * 0.6));
}

namespace {

struct NegativeTimeModel {
  void begin() {}
  MoveTime next(const Vec2&) { return MoveTime{true, -1.0}; }
};

}  // namespace

SCENARIO("retiming reports bad iteration counts and model failures") {
  const auto points = points_of<4>({Vec2(0.1, 0.0)});
  RetimedPlan<4> plan;
  ConstantSpeedMotion model(tool(0.2, 0.1, 0.5));
  RetimingParams too_many;
  too_many.iterations = fidseek::search::kMaxRetimingIterations + 1;
  CHECK(fidseek::search::retime(points, Vec2::Zero(), model, too_many, plan) ==
        SearchStatus::kInvalidParameters);
  NegativeTimeModel broken;
  CHECK(fidseek::search::retime(points, Vec2::Zero(), broken, RetimingParams(), plan) ==
        SearchStatus::kModelFailure);
  CHECK(fidseek::search::retime(points, Vec2(std::nan(""), 0.0), model, RetimingParams(), plan) ==
        SearchStatus::kNotFinite);
}
