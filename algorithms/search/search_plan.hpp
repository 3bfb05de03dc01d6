#pragma once
// The two search plans of the paper, each from its inputs to retimed arm targets.
//
// Stochastic (sec. 2.1.2-2.1.5): draw n samples of the base position from the filter's
// predicted marginal N(mean, cov) in W (eq. 6); discretise and order them (sec. 2.1.3); turn
// each cell centre c, a hypothesis of where the base is at t0, into where the fiducial p_i then
// is relative to the base, s = R(-theta) (p_i - c); compensate and retime (eq. 7, alg. 2).
//
// Spiral (sec. 2.1.1): the spiral of eq. 1 about the expected fiducial position in the base
// frame; compensate and retime.
//
//   StochasticPlan<256> plan;                  // caller-owned storage, reused across plans
//   SearchStatus s = plan_stochastic_search(request, params, rng, model, plan);
//   if (s == SearchStatus::kOk) { ...plan.retimed.points... }
//
// Nothing here allocates; capacities are template parameters.

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/common/random.hpp"
#include "algorithms/search/grid_discretisation.hpp"
#include "algorithms/search/iterative_retiming.hpp"
#include "algorithms/search/search_status.hpp"
#include "algorithms/search/spiral.hpp"

#include <cstddef>
#include <optional>

namespace fidseek::search {

inline constexpr std::size_t kDefaultSampleCapacity = 256;
inline constexpr std::size_t kDefaultSpiralCapacity = 64;

struct StochasticSearchRequest {
  Vec2 base_mean = Vec2::Zero();            // predicted base position at t0, W (m)
  Mat2 base_covariance = Mat2::Identity();  // its 2x2 covariance, W (m^2)
  double base_heading = 0.0;                // theta at t0 (rad)
  Vec2 fiducial = Vec2::Zero();             // p_i, W (m)
  Vec2 base_velocity = Vec2::Zero();        // v_b in the base frame at t0 (m/s)
};

struct StochasticSearchParams {
  std::size_t sample_count = kDefaultSampleCapacity;  // n_s, at most the plan's capacity
  double grid_pitch = 0.014;                          // gamma, m (paper sec. 3)
  RetimingParams retiming;
};

template <std::size_t Capacity = kDefaultSampleCapacity>
struct StochasticPlan {
  FixedVector<Vec2, Capacity> samples;        // base-position draws, W (fig. 3(a))
  FixedVector<GridCell, Capacity> cells;      // ordered cells, W, most likely first
  FixedVector<Vec2, Capacity> search_points;  // cell hypotheses as fiducial offsets, B(t0)
  RetimedPlan<Capacity> retimed;              // compensated, retimed arm targets, B
};

template <std::size_t Capacity, typename Model>
[[nodiscard]] SearchStatus plan_stochastic_search(const StochasticSearchRequest& request,
                                                  const StochasticSearchParams& params,
                                                  Xoshiro256StarStar& rng, Model& model,
                                                  StochasticPlan<Capacity>& plan) {
  plan.samples.clear();
  plan.cells.clear();
  plan.search_points.clear();
  plan.retimed.clear();
  if (params.sample_count == 0 || params.sample_count > Capacity) {
    return SearchStatus::kInvalidParameters;
  }
  if (!std::isfinite(request.base_heading) || !request.fiducial.allFinite()) {
    return SearchStatus::kNotFinite;
  }
  const std::optional<GaussianSampler2> sampler =
      GaussianSampler2::make(request.base_mean, request.base_covariance);
  if (!sampler) {
    return SearchStatus::kCovarianceNotPositive;
  }
  // eq. 6: s_k ~ N(x_hat, Sigma), position marginal.
  bool stored = true;
  for (std::size_t k = 0; k < params.sample_count; ++k) {
    stored = plan.samples.push_back(sampler->sample(rng)) && stored;
  }
  if (!stored) {
    return SearchStatus::kCapacityExceeded;
  }
  // sec. 2.1.3
  SearchStatus status = discretise(plan.samples, request.base_mean, request.base_covariance,
                                   params.grid_pitch, plan.cells);
  if (status != SearchStatus::kOk) {
    return status;
  }
  // Where the fiducial is relative to a base at c: R(-theta) (p_i - c).
  for (const GridCell& cell : plan.cells) {
    stored = plan.search_points.push_back(
                 rotate(-request.base_heading, request.fiducial - cell.centre)) &&
             stored;
  }
  if (!stored) {
    return SearchStatus::kCapacityExceeded;
  }
  // eq. 7 and alg. 2
  return retime(plan.search_points, request.base_velocity, model, params.retiming, plan.retimed);
}

template <std::size_t Capacity = kDefaultSpiralCapacity>
struct SpiralPlan {
  FixedVector<Vec2, Capacity> search_points;  // eq. 1 about the centre, B(t0)
  RetimedPlan<Capacity> retimed;              // compensated, retimed arm targets, B
};

// centre: the expected (dead-reckoned) fiducial position relative to the base at t0, B (m).
template <std::size_t Capacity, typename Model>
[[nodiscard]] SearchStatus plan_spiral_search(const Vec2& centre, const Vec2& base_velocity,
                                              const SpiralParams& spiral,
                                              const RetimingParams& retiming, Model& model,
                                              SpiralPlan<Capacity>& plan) {
  plan.retimed.clear();
  const SearchStatus status = spiral_points(centre, spiral, plan.search_points);
  if (status != SearchStatus::kOk) {
    return status;
  }
  return retime(plan.search_points, base_velocity, model, retiming, plan.retimed);
}

}  // namespace fidseek::search
