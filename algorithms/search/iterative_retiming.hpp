#pragma once
// Iterative retiming of the search points (paper alg. 2) over a motion-time model.
//
// Given points s_k (base frame at t0, in execution order) and the base velocity v_b:
//   delta^0 = model(s)                                  (uncompensated points)
//   for j = 1 .. n_i:
//     T_k - t0 = sum_{m<=k} delta_m^{j-1}
//     s_hat^j_k = s_k - v_b (T_k - t0)                  (eq. 7, velocity_compensation.hpp)
//     delta^j = model(s_hat^j)
// The model is fed the compensated points, which are where the arm is commanded relative to the
// base at arrival (see velocity_compensation.hpp). A point the model reports unreachable in any
// pass is dropped for good; the following points are timed from the last reachable one.
//
// Model is any type with `void begin()` and `MoveTime next(const Point&)` (motion_time.hpp),
// Point a Vec2 ground point or a ToolAim (tool_aim.hpp: eq. 7 moves its ground crossing).
// Capacity is a template parameter; all storage lives in the caller's RetimedPlan.

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/common/motion_time.hpp"
#include "algorithms/search/search_status.hpp"
#include "algorithms/search/velocity_compensation.hpp"

#include <cmath>
#include <cstddef>

namespace fidseek::search {

inline constexpr std::size_t kMaxRetimingIterations = 16;

struct RetimingParams {
  std::size_t iterations = 5;  // n_i (paper sec. 3.2)
};

template <std::size_t Capacity, typename Point = Vec2>
struct RetimedPlan {
  using PointType = Point;
  // Final compensated points s_hat^{n_i}, in execution order (base frame, m).
  FixedVector<Point, Capacity> points;
  // delta_k: the model's move + settle time into each final point (s).
  FixedVector<double, Capacity> move_times;
  // T_k - t0 = cumulative move_times: when the arm arrives at each final point (s).
  FixedVector<double, Capacity> arrival_times;
  // Index, in the input, of each final point.
  FixedVector<std::size_t, Capacity> source_index;
  // Indices, in the input, of the points dropped as unreachable, in the order they were dropped.
  FixedVector<std::size_t, Capacity> dropped;
  // iteration_rmse[j-1] = sqrt(mean_k ||s_hat^j_k - s_hat^{j-1}_k||^2) over the points
  // compensated in iteration j, with s_hat^0 = s (paper fig. 3(c)).
  FixedVector<double, kMaxRetimingIterations> iteration_rmse;
  // sqrt(mean_k ||v_b (T^{n_i}_k - T^{n_i - 1}_k)||^2): how far the final points are from being
  // compensated for their own arrival times (0 at the fixed point).
  double residual_rmse = 0.0;

  void clear() {
    points.clear();
    move_times.clear();
    arrival_times.clear();
    source_index.clear();
    dropped.clear();
    iteration_rmse.clear();
    residual_rmse = 0.0;
  }
};

namespace detail {

// One pass of the model over plan.points: fills move_times, drops the unreachable points.
template <std::size_t Capacity, typename Point, typename Model>
[[nodiscard]] SearchStatus time_points(Model& model, RetimedPlan<Capacity, Point>& plan) {
  model.begin();
  std::size_t kept = 0;
  const std::size_t n = plan.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const MoveTime move = model.next(plan.points[k]);
    if (!move.reachable) {
      if (!plan.dropped.push_back(plan.source_index[k])) {
        return SearchStatus::kCapacityExceeded;  // unreachable: each input point drops once
      }
      continue;
    }
    if (!std::isfinite(move.seconds) || move.seconds < 0.0) {
      return SearchStatus::kModelFailure;
    }
    plan.points[kept] = plan.points[k];
    plan.source_index[kept] = plan.source_index[k];
    plan.move_times[kept] = move.seconds;
    ++kept;
  }
  plan.points.truncate(kept);
  plan.source_index.truncate(kept);
  plan.move_times.truncate(kept);
  return SearchStatus::kOk;
}

}  // namespace detail

// Retimes `points` into `plan` (cleared first). Returns kNoReachablePoint if every point was
// dropped, kInvalidParameters if iterations > kMaxRetimingIterations.
template <std::size_t NIn, std::size_t Capacity, typename Point, typename Model>
[[nodiscard]] SearchStatus retime(const FixedVector<Point, NIn>& points, const Vec2& base_velocity,
                                  Model& model, const RetimingParams& params,
                                  RetimedPlan<Capacity, Point>& plan) {
  static_assert(Capacity >= NIn, "the plan must hold every input point");
  plan.clear();
  if (params.iterations > kMaxRetimingIterations) {
    return SearchStatus::kInvalidParameters;
  }
  if (!base_velocity.allFinite()) {
    return SearchStatus::kNotFinite;
  }
  // Capacity >= NIn, so none of these pushes can fail.
  bool stored = true;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!finite_point(points[k])) {
      return SearchStatus::kNotFinite;
    }
    stored = plan.points.push_back(points[k]) && stored;
    stored = plan.source_index.push_back(k) && stored;
    stored = plan.move_times.push_back(0.0) && stored;
  }
  if (!stored) {
    return SearchStatus::kCapacityExceeded;
  }

  // alg. 2 line 1: delta^0 from the uncompensated points.
  SearchStatus status = detail::time_points(model, plan);
  if (status != SearchStatus::kOk) {
    return status;
  }
  for (std::size_t j = 1; j <= params.iterations; ++j) {
    // alg. 2 line 3: s_hat^j with T from delta^{j-1} (eq. 7).
    double elapsed = 0.0;
    double squared_sum = 0.0;
    const std::size_t n = plan.points.size();
    for (std::size_t k = 0; k < n; ++k) {
      elapsed += plan.move_times[k];
      const Point compensated =
          compensate_base_motion(points[plan.source_index[k]], base_velocity, elapsed);
      squared_sum += squared_shift(compensated, plan.points[k]);
      plan.points[k] = compensated;
    }
    const double rmse = n == 0 ? 0.0 : std::sqrt(squared_sum / static_cast<double>(n));
    if (!plan.iteration_rmse.push_back(rmse)) {
      return SearchStatus::kCapacityExceeded;  // iterations <= kMaxRetimingIterations
    }
    // alg. 2 line 4: delta^j from the compensated points.
    status = detail::time_points(model, plan);
    if (status != SearchStatus::kOk) {
      return status;
    }
  }

  // Arrival times of the final points, and how far they are from their own fixed point.
  double elapsed = 0.0;
  double residual_sum = 0.0;
  const std::size_t n = plan.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    elapsed += plan.move_times[k];
    if (!plan.arrival_times.push_back(elapsed)) {
      return SearchStatus::kCapacityExceeded;
    }
    const Point at_arrival =
        compensate_base_motion(points[plan.source_index[k]], base_velocity, elapsed);
    residual_sum += squared_shift(at_arrival, plan.points[k]);
  }
  plan.residual_rmse = n == 0 ? 0.0 : std::sqrt(residual_sum / static_cast<double>(n));
  return n == 0 ? SearchStatus::kNoReachablePoint : SearchStatus::kOk;
}

}  // namespace fidseek::search
