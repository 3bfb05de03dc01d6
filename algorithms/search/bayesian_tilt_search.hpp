#pragma once
// The `bayesian-6dof` search plan (issue 12): the `bayesian` plan (bayesian_search.hpp) over a
// belief in position and tube lean (tilt_belief.hpp), choosing each point's ground crossing and
// the tool's lean together.
//
//   auto plan = std::make_unique<BayesianTiltPlan<64, 11, 32>>();   // start-up: ~5 MB
//   SearchStatus s = plan_bayesian_tilt_search(request, params, belief, model, *plan);
//
// Candidates: the bayesian plan's triangular lattice of error hypotheses e_c, each offered at
// the leans lambda_j = tau_0 + step_j (a, b), |a|, |b| <= lean_rings (tau_0 the prior's mean).
// Greedy order, every point assuming the ones before it missed:
//   k-th point = argmax_{c, j}  p_d m_{c,j} / tau_{c,j},
//   m_{c,j} = the belief's mass in the lenses of (G e_c, lambda_j) after the misses before,
//   tau_{c,j} = settle + max(trapezoid(|tool move|; tool speed, acceleration),
//                            trapezoid(|lambda_j - lambda_{k-1}|; wrist speed, acceleration)),
// the tool move being -G (e_c - e_{k-1}) + h (lambda_j - lambda_{k-1}) (the tool stands h above
// its ground crossing, leaning), the wrist turn |lambda_j - lambda_{k-1}| rad in small angles.
// Row sweeps as in the bayesian plan, at the previous point's lean (the wrist holds, the tool
// runs along the lattice row): the swept mass is the sum of the lenses passed, and the plan
// takes them all as missed. With the mission's negative information along the path, paired
// (270 runs each): tilted.toml +0.65 +- 0.24 fiducials, hard.toml +0.46 +- 0.18.
// Stops like the bayesian plan. The search is lazy: a candidate's 25 lens masses are computed
// only when the mass of its disc over every lean, divided by its move time, could beat the
// best score so far (the result is the exhaustive greedy's; the work is a fraction of it), and
// then all together, the disc's cells found once (TiltBelief::detection_masses: 11.0 -> 4.8 ms
// for 8 points, BM_BayesianTiltPlan).
// Points are ToolAims (B); the model (the kinematic planner)
// times them with the tilted IK, and alg. 2 compensates their ground crossings (eq. 7).
// Nothing here allocates.

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/common/tool_aim.hpp"
#include "algorithms/search/bayesian_search.hpp"
#include "algorithms/search/iterative_retiming.hpp"
#include "algorithms/search/search_status.hpp"
#include "algorithms/search/tilt_belief.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace fidseek::search {

inline constexpr std::size_t kTiltGridSide = 80;
inline constexpr std::size_t kTiltLeanSide = 7;
inline constexpr std::size_t kMaxLeanRings = 2;
inline constexpr std::size_t kLeanCandidateCapacity =
    (2 * kMaxLeanRings + 1) * (2 * kMaxLeanRings + 1);

struct BayesianTiltSearchRequest {
  BayesianSearchRequest position;  // the bayesian plan's request (base, fiducial, aim, growth)
  Vec2 tool_lean = Vec2::Zero();   // the tool's lean at t0, B
};

struct BayesianTiltSearchParams {
  BayesianSearchParams position;  // detection radius, p_d, lattice, tool move, retiming
  // Candidate leans: tau_0 + lean_step (a, b), |a|, |b| <= lean_rings (tan). 0.086 (4.9 deg):
  // a tube between two candidates is at most 0.061 from one, its lens then 4 mm narrower than
  // the disc, still wider than half the lattice pitch.
  double lean_step = 0.086;
  std::size_t lean_rings = 2;
  double tool_height = 0.10;        // h (m): the search height
  double wrist_speed = 1.0;         // rad/s, the joints' speed
  double wrist_acceleration = 4.0;  // rad/s^2
};

[[nodiscard]] inline bool valid(const BayesianTiltSearchParams& p, std::size_t capacity) {
  return valid(p.position, capacity) && p.lean_step > 0.0 && std::isfinite(p.lean_step) &&
         p.lean_rings <= kMaxLeanRings && p.tool_height > 0.0 && std::isfinite(p.tool_height) &&
         p.wrist_speed > 0.0 && std::isfinite(p.wrist_speed) && p.wrist_acceleration > 0.0 &&
         std::isfinite(p.wrist_acceleration);
}

template <std::size_t GridSide = kTiltGridSide, std::size_t LeanSide = kTiltLeanSide,
          std::size_t Capacity = kBayesianPointCapacity>
struct BayesianTiltPlan {
  TiltBelief<GridSide, LeanSide> scratch;  // the belief if every point misses (unnormalised)
  FixedVector<Vec2, kBayesianCandidateCapacity> candidates;                        // e_c, W
  FixedVector<int, kBayesianCandidateCapacity> candidate_row;                      // lattice b
  FixedVector<Vec2, kLeanCandidateCapacity> leans;                                 // lambda_j, W
  std::array<double, kBayesianCandidateCapacity * kLeanCandidateCapacity> mass{};  // m_{c,j}
  // Lazy greedy: m_{c,j} is computed only for candidates whose bound could beat the best so
  // far; bound_c = the disc's mass over every lean (tilt_belief.hpp any_lean_mass_bound).
  std::array<double, kBayesianCandidateCapacity> bound{};
  std::array<bool, kBayesianCandidateCapacity> known{};
  typename TiltBelief<GridSide, LeanSide>::DiscCells disc_cells;  // a candidate's disc, mapped
  FixedVector<Vec2, Capacity> point_errors;                       // e_k, W
  FixedVector<Vec2, Capacity> point_leans;                        // lambda_k, W
  FixedVector<double, Capacity> point_probability;                // p_d m_k / Z when chosen
  FixedVector<ToolAim, Capacity> search_points;                   // B(t0), in order
  RetimedPlan<Capacity, ToolAim> retimed;
};

// trapezoid(d; v, a): the straight move of bayesian_search.hpp without the settle.
[[nodiscard]] inline double trapezoid_time(double d, double v, double a) {
  return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
}

template <std::size_t GridSide, std::size_t LeanSide, std::size_t Capacity, typename Model>
[[nodiscard]] SearchStatus plan_bayesian_tilt_search(
    const BayesianTiltSearchRequest& request, const BayesianTiltSearchParams& params,
    const TiltBelief<GridSide, LeanSide>& belief, Model& model,
    BayesianTiltPlan<GridSide, LeanSide, Capacity>& plan) {
  plan.candidates.clear();
  plan.candidate_row.clear();
  plan.leans.clear();
  plan.point_errors.clear();
  plan.point_leans.clear();
  plan.point_probability.clear();
  plan.search_points.clear();
  plan.retimed.clear();
  const BayesianSearchRequest& at = request.position;
  const BayesianSearchParams& pp = params.position;
  if (!valid(params, Capacity)) {
    return SearchStatus::kInvalidParameters;
  }
  if (!at.base_mean.allFinite() || !std::isfinite(at.base_heading) || !at.fiducial.allFinite() ||
      !at.base_velocity.allFinite() || !at.tool_ground.allFinite() || !std::isfinite(at.tau) ||
      !request.tool_lean.allFinite()) {
    return SearchStatus::kNotFinite;
  }
  const double c = pp.detection_radius;
  const double pd = pp.detection_probability;
  const double pitch = pp.point_pitch > 0.0 ? pp.point_pitch : std::sqrt(3.0) * c;
  const double h = params.tool_height;
  plan.scratch = belief;
  const Mat2 g_start = at.growth.map(at.tau);
  if (!g_start.allFinite() || !(std::abs(g_start.determinant()) > 0.0)) {
    return SearchStatus::kNotFinite;
  }
  detail::lay_candidates(belief, pitch, g_start, plan.candidates, {&plan.candidate_row});
  const auto rings = static_cast<double>(params.lean_rings);
  for (double a = -rings; a <= rings; a += 1.0) {
    for (double b = -rings; b <= rings; b += 1.0) {
      static_cast<void>(plan.leans.push_back(belief.prior().mean + params.lean_step * Vec2(a, b)));
    }
  }
  const std::size_t n = plan.candidates.size();
  const std::size_t nl = plan.leans.size();
  double elapsed = 0.0;
  double refreshed_at = -1.0;
  Mat2 g = Mat2::Identity();
  typename TiltBelief<GridSide, LeanSide>::DiscMap through_g;
  const auto update_mass = [&](std::size_t i) {
    plan.scratch.detection_masses(through_g, g * plan.candidates[i], plan.leans, c, plan.disc_cells,
                                  &plan.mass[i * nl]);
    plan.known[i] = true;
  };
  const auto update_bound = [&](std::size_t i) {
    plan.bound[i] = plan.scratch.any_lean_mass_bound(through_g, g * plan.candidates[i], c);
    plan.known[i] = false;
  };
  const auto refresh = [&] {
    g = at.growth.map(at.tau + elapsed);
    through_g = plan.scratch.disc_map(g);
    for (std::size_t i = 0; i < n; ++i) {
      update_bound(i);
    }
    refreshed_at = elapsed;
  };
  // The present aim, in the lattice's terms (bayesian_search.hpp), and the present lean (W).
  const Vec2 aim_error = at.fiducial - at.base_mean - rotate(at.base_heading, at.tool_ground);
  Vec2 previous = g_start.inverse() * aim_error;
  Vec2 previous_lean = rotate(at.base_heading, request.tool_lean);
  std::size_t previous_index = n;        // the previous point's candidate (n: the present aim)
  std::size_t previous_lean_index = nl;  // and its lean (nl: the present lean)
  double remaining = plan.scratch.total();
  const double overlap2 = (2.0 * c + 1e-9) * (2.0 * c + 1e-9);
  for (std::size_t k = 0; k < pp.max_points && remaining > 0.0; ++k) {
    if (refreshed_at < 0.0 || elapsed - refreshed_at >= pp.growth_refresh) {
      refresh();
    }
    std::size_t best = n * nl;
    double best_score = 0.0;
    double best_time = 0.0;
    // Row sweeps (bayesian_search.hpp) at the previous point's lean: the wrist holds still, the
    // tool runs along the row, and the swept mass is the sum of the lenses passed.
    std::size_t sweep_first = n;
    std::size_t sweep_last = n;
    if (pp.row_sweeps && previous_index < n && previous_lean_index < nl) {
      const std::size_t j = previous_lean_index;
      const auto [row_first, row_last] = detail::row_span(plan.candidate_row, previous_index);
      // m_{c,j} where known, else the bound on it.
      const auto held = [&](std::size_t i) {
        return plan.known[i] ? plan.mass[i * nl + j] : plan.bound[i];
      };
      for (const int step : {1, -1}) {
        const std::size_t end = step > 0 ? row_last : row_first;
        double rest = 0.0;  // bounds on the lenses beyond the one reached
        for (std::size_t i = previous_index; i != end;) {
          i = step > 0 ? i + 1 : i - 1;
          rest += held(i);
        }
        double swept = 0.0;
        for (std::size_t i = previous_index; i != end;) {
          i = step > 0 ? i + 1 : i - 1;
          // The tool is at the previous candidate, so the move time grows along the row.
          const double tool = (g * (plan.candidates[i] - previous)).norm();
          const double time =
              pp.settle_time + trapezoid_time(tool, pp.tool_speed, pp.tool_acceleration);
          if (detail::bound_slack(swept + rest) < best_score * time) {
            break;  // every farther candidate is slower still and sweeps at most this
          }
          rest -= held(i);
          if (!plan.known[i]) {
            update_mass(i);
          }
          const double m = plan.mass[i * nl + j];
          swept += m;
          const std::size_t index = i * nl + j;
          const double score = swept / time;
          if (m > 0.0 &&
              (score > best_score || (score == best_score && score > 0.0 && index < best))) {
            best_score = score;
            best = index;
            best_time = time;
            sweep_first = step > 0 ? previous_index + 1 : i;
            sweep_last = step > 0 ? i : previous_index - 1;
          }
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (plan.bound[i] <= 0.0) {
        continue;
      }
      const Vec2 ground_move = -(g * (plan.candidates[i] - previous));
      for (std::size_t j = 0; j < nl; ++j) {
        const Vec2 turn = plan.leans[j] - previous_lean;
        const double tool = (ground_move + h * turn).norm();
        const double time =
            pp.settle_time +
            std::max(trapezoid_time(tool, pp.tool_speed, pp.tool_acceleration),
                     trapezoid_time(turn.norm(), params.wrist_speed, params.wrist_acceleration));
        // Cannot beat the best: its mass is at most the bound (kept by subtraction, so a
        // few ulps of slack).
        if (plan.bound[i] * (1.0 + 1e-9) / time <= best_score) {
          continue;
        }
        if (!plan.known[i]) {
          update_mass(i);
        }
        const double m = plan.mass[i * nl + j];
        if (m <= 0.0) {
          continue;
        }
        const double score = m / time;
        // The first (c, j) of the highest score, as in bayesian_search.hpp.
        if (score > best_score || (score == best_score && score > 0.0 && i * nl + j < best)) {
          best_score = score;
          best = i * nl + j;
          best_time = time;
          sweep_first = n;
          sweep_last = n;
        }
      }
    }
    if (best == n * nl || pd * plan.mass[best] / remaining < pp.min_detection_probability) {
      break;
    }
    const std::size_t bi = best / nl;
    const std::size_t bj = best % nl;
    const Vec2 e = plan.candidates[bi];
    const Vec2 lean = plan.leans[bj];
    const Vec2 moved = g * e;
    const double chosen_mass = plan.mass[best];
    static_cast<void>(plan.point_errors.push_back(e));
    static_cast<void>(plan.point_leans.push_back(lean));
    static_cast<void>(plan.point_probability.push_back(pd * chosen_mass / remaining));
    static_cast<void>(plan.search_points.push_back(
        ToolAim{rotate(-at.base_heading, at.fiducial - at.base_mean - moved),
                rotate(-at.base_heading, lean)}));
    // Plan as if it missed, at every lens the move passes.
    if (sweep_first == n) {
      sweep_first = bi;
      sweep_last = bi;
    }
    for (std::size_t p = sweep_first; p <= sweep_last; ++p) {
      const Vec2 passed = g * plan.candidates[p];
      remaining -= pd * plan.scratch.observe_miss_unnormalised(through_g, passed, lean, c, pd);
      for (std::size_t i = 0; i < n; ++i) {
        if ((g * plan.candidates[i] - passed).squaredNorm() <= overlap2) {
          update_bound(i);
        }
      }
    }
    previous = e;
    previous_lean = lean;
    previous_index = bi;
    previous_lean_index = bj;
    elapsed += best_time;
  }
  if (plan.search_points.empty()) {
    return SearchStatus::kNoReachablePoint;
  }
  return retime(plan.search_points, at.base_velocity, model, pp.retiming, plan.retimed);
}

}  // namespace fidseek::search
