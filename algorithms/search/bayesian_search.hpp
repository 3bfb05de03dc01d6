#pragma once
// The `bayesian` search plan (DESIGN.md "Beyond the paper"): points chosen on the belief over
// the base's position error (belief_grid.hpp) by probability of detection per unit of move
// time, each assuming the ones before it missed, then compensated and retimed like the paper's
// plans (eq. 7, alg. 2).
//
//   BayesianPlan<64, 32> plan;                      // caller-owned storage, reused
//   SearchStatus s = plan_bayesian_search(request, params, belief, model, plan);
//
// Candidates: a triangular lattice of error hypotheses e_c, rows along the track, pitch
// q = sqrt(3) c by default: the widest lattice whose detection discs of radius c still cover
// the plane (each disc then covers 3 sqrt(3) / 2 c^2 = 74 mm^2 of new ground for c = 5.35 mm;
// a square lattice must close to sqrt(2) c, 57 mm^2; a 14 mm grid leaves gaps in a 10.7 mm
// detection band). Greedy order, with
// e_0 the hypothesis the tool's present aim covers:
//   k-th point = argmax_c  p_d m_c / tau(||e_c - e_{k-1}||),
//   m_c = belief mass within c of e_c after misses at points 0 .. k-1,
//   tau(d) = settle + trapezoid(d; tool speed, tool acceleration),
// stopping after max_points or when the best point's detection probability p_d m_c / Z (Z the
// belief's remaining mass) falls below min_detection_probability.
// Row sweeps (row_sweeps): the sensor sees a crossing while the tool moves (a central chord of
// the 10.7 mm band lasts 43 ms at 0.25 m/s, the response 1 ms), so a move along a lattice row
// tests every hypothesis it passes over. For a candidate in the previous point's row, m_c is the
// sum of the discs' masses from the one after the previous point to the candidate (the discs
// overlap by a lens each, counted twice: an ordering score, not a probability), and the plan
// takes all of them as missed. Rows run along the track, the belief's long axis, so a sweep
// covers the along-track tail a point at a time cannot reach in the search window: hard.toml,
// 30 repetitions, paired, with the mission's negative information along the executed path
// (fiducial_search_mission.cpp): +0.39 +- 0.16 fiducials; worn.toml (untuned) +0.36 +- 0.16. The
// aim points differ by exactly the hypotheses' differences (g = p_i - e), so tau is a straight-line
// tool-move estimate; the kinematic planner then times the chosen points (alg. 2). Nothing here
// allocates.

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/search/belief_grid.hpp"
#include "algorithms/search/iterative_retiming.hpp"
#include "algorithms/search/search_status.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace fidseek::search {

inline constexpr std::size_t kBayesianGridSide = 80;
inline constexpr std::size_t kBayesianPointCapacity = 32;
inline constexpr std::size_t kBayesianCandidateSide = 41;  // per axis, odd: one on e = 0
inline constexpr std::size_t kBayesianCandidateCapacity =
    kBayesianCandidateSide * kBayesianCandidateSide;

struct BayesianSearchRequest {
  Vec2 base_mean = Vec2::Zero();      // b_hat at t0, W (m)
  double base_heading = 0.0;          // theta at t0 (rad)
  Vec2 fiducial = Vec2::Zero();       // p_i, W (m)
  Vec2 base_velocity = Vec2::Zero();  // v_b in B at t0 (m/s)
  Vec2 tool_ground = Vec2::Zero();    // where the beam is aimed at t0, B (m)
  // How the error moves over the plan: e(t) = G(tau) e_b, tau = time since the filter's last
  // update (belief_grid.hpp), with tau at t0 here.
  ErrorGrowth growth;
  double tau = 0.0;  // s
};

struct BayesianSearchParams {
  // c (m): R - r_b = 5.35 mm for the 12.7 mm tube and a 1 mm beam, less H tan(alpha) / 2 =
  // 0.58 mm for a tool tilted by alpha = 1 deg over the 66.7 mm tube.
  double detection_radius = 0.00477;
  double detection_probability = 0.95;  // p_d
  double point_pitch = 0.0;             // q (m); 0: sqrt(3) c
  std::size_t max_points = 24;          // at most the plan's capacity
  double min_detection_probability = 1e-3;
  // Move-time estimate for the ordering.
  double tool_speed = 0.25;        // m/s: 1 rad/s joints on a ~0.25 m lever
  double tool_acceleration = 1.0;  // m/s^2: 4 rad/s^2 on the same lever
  double settle_time = 0.05;       // s
  // How far the plan's estimated clock may run before the lattice's masses are recomputed
  // through the new G (s).
  double growth_refresh = 1.0;
  bool row_sweeps = true;  // score and miss a move along a row by every disc it passes
  RetimingParams retiming;
};

template <std::size_t GridSide = kBayesianGridSide, std::size_t Capacity = kBayesianPointCapacity>
struct BayesianPlan {
  BeliefGrid<GridSide> scratch;  // the belief if every point of the plan misses (unnormalised)
  FixedVector<Vec2, kBayesianCandidateCapacity> candidates;        // e_c, W
  FixedVector<double, kBayesianCandidateCapacity> candidate_mass;  // m_c (unnormalised)
  // The lattice row of each candidate (rows hold consecutive candidates, along-track order),
  // and the running sum of candidate_mass over the candidates before each (row sweeps).
  FixedVector<int, kBayesianCandidateCapacity> candidate_row;
  FixedVector<double, kBayesianCandidateCapacity + 1> mass_before;
  FixedVector<Vec2, Capacity> point_errors;         // e_k of each chosen point, W
  FixedVector<double, Capacity> point_probability;  // p_d m_k / Z when chosen
  FixedVector<Vec2, Capacity> search_points;        // fiducial offsets s_k, B(t0), in order
  RetimedPlan<Capacity> retimed;                    // compensated, retimed arm targets, B
};

// tau(d): straight-line move of length d at the tool's speed and acceleration, plus settle.
[[nodiscard]] inline double estimated_move_time(double d, const BayesianSearchParams& p) {
  const double v = p.tool_speed;
  const double a = p.tool_acceleration;
  const double cruise = d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);
  return p.settle_time + cruise;
}

[[nodiscard]] inline bool valid(const BayesianSearchParams& p, std::size_t capacity) {
  return p.detection_radius > 0.0 && std::isfinite(p.detection_radius) &&
         p.detection_probability > 0.0 && p.detection_probability <= 1.0 && p.point_pitch >= 0.0 &&
         std::isfinite(p.point_pitch) && p.max_points > 0 && p.max_points <= capacity &&
         p.min_detection_probability >= 0.0 && p.tool_speed > 0.0 && p.tool_acceleration > 0.0 &&
         p.settle_time >= 0.0 && std::isfinite(p.tool_speed) &&
         std::isfinite(p.tool_acceleration) && std::isfinite(p.settle_time) &&
         p.growth_refresh > 0.0;
}

namespace detail {

// Triangular lattice about e = 0 in the error's own space at the plan's start (pitch q there),
// rows across the track sqrt(3)/2 q apart, every other row shifted by q / 2, mapped back into
// the belief's terms by G^-1 and kept where it falls inside the grid. (A belief carried from a
// missed fiducial describes the error at an earlier time, G > I: a lattice laid in its own
// terms would open gaps between the discs.)
// Belief: a BeliefGrid or a TiltBelief (heading, half extents, contains).
template <typename Belief>
void lay_candidates(const Belief& belief, double pitch, const Mat2& g,
                    FixedVector<Vec2, kBayesianCandidateCapacity>& candidates,
                    FixedVector<int, kBayesianCandidateCapacity>* rows = nullptr) {
  constexpr double kHalfSide = 0.5 * static_cast<double>(kBayesianCandidateSide - 1);
  const double row = 0.5 * std::sqrt(3.0) * pitch;
  const double stretch = std::max(1.0, g.norm());  // Frobenius norm: bounds the operator norm
  const double nu = std::min(kHalfSide, std::floor(stretch * belief.half_extent_u() / pitch));
  const double nw = std::min(kHalfSide, std::floor(stretch * belief.half_extent_w() / row));
  const Mat2 back = g.inverse();
  for (double b = -nw; b <= nw; b += 1.0) {
    const double shift = std::fmod(std::abs(b), 2.0) == 1.0 ? 0.5 * pitch : 0.0;
    for (double a = -nu; a <= nu; a += 1.0) {
      const Vec2 e = back * rotate(belief.heading(), Vec2(a * pitch + shift, b * row));
      if (belief.contains(e)) {
        static_cast<void>(candidates.push_back(e));
        if (rows != nullptr) {
          static_cast<void>(rows->push_back(static_cast<int>(b)));
        }
      }
    }
  }
}

}  // namespace detail

template <std::size_t GridSide, std::size_t Capacity, typename Model>
[[nodiscard]] SearchStatus plan_bayesian_search(const BayesianSearchRequest& request,
                                                const BayesianSearchParams& params,
                                                const BeliefGrid<GridSide>& belief, Model& model,
                                                BayesianPlan<GridSide, Capacity>& plan) {
  plan.candidates.clear();
  plan.candidate_mass.clear();
  plan.candidate_row.clear();
  plan.mass_before.clear();
  plan.point_errors.clear();
  plan.point_probability.clear();
  plan.search_points.clear();
  plan.retimed.clear();
  if (!valid(params, Capacity)) {
    return SearchStatus::kInvalidParameters;
  }
  if (!request.base_mean.allFinite() || !std::isfinite(request.base_heading) ||
      !request.fiducial.allFinite() || !request.base_velocity.allFinite() ||
      !request.tool_ground.allFinite() || !std::isfinite(request.tau)) {
    return SearchStatus::kNotFinite;
  }
  const double c = params.detection_radius;
  const double pd = params.detection_probability;
  const double pitch = params.point_pitch > 0.0 ? params.point_pitch : std::sqrt(3.0) * c;
  plan.scratch = belief;
  const Mat2 g_start = request.growth.map(request.tau);
  if (!g_start.allFinite() || !(std::abs(g_start.determinant()) > 0.0)) {
    return SearchStatus::kNotFinite;
  }
  detail::lay_candidates(belief, pitch, g_start, plan.candidates, &plan.candidate_row);
  const std::size_t n = plan.candidates.size();
  for (std::size_t i = 0; i < n; ++i) {
    static_cast<void>(plan.candidate_mass.push_back(0.0));
    static_cast<void>(plan.mass_before.push_back(0.0));
  }
  static_cast<void>(plan.mass_before.push_back(0.0));
  // The candidates a move from `from` to `to` tests: `to` alone, or with row sweeps every one
  // after `from` along their common row up to `to`, as the index range [first, last].
  const auto swept = [&](std::size_t from, std::size_t to) {
    if (!params.row_sweeps || from >= n || from == to ||
        plan.candidate_row[from] != plan.candidate_row[to]) {
      return std::pair<std::size_t, std::size_t>{to, to};
    }
    return to > from ? std::pair<std::size_t, std::size_t>{from + 1, to}
                     : std::pair<std::size_t, std::size_t>{to, from - 1};
  };
  // G at the time the k-th point is tested; the masses are recomputed for the whole lattice
  // whenever the plan's estimated clock has moved growth_refresh on since the last time.
  double elapsed = 0.0;
  double refreshed_at = -1.0;
  Mat2 g = Mat2::Identity();
  typename BeliefGrid<GridSide>::DiscMap through_g;
  const auto refresh = [&] {
    g = request.growth.map(request.tau + elapsed);
    through_g = plan.scratch.disc_map(g);
    for (std::size_t i = 0; i < n; ++i) {
      plan.candidate_mass[i] = plan.scratch.disc_mass(through_g, g * plan.candidates[i], c);
    }
    refreshed_at = elapsed;
  };
  // The error the present aim covers, in the lattice's terms: G e_0 = p_i - b_hat - R g_B.
  const Vec2 aim_error =
      request.fiducial - request.base_mean - rotate(request.base_heading, request.tool_ground);
  Vec2 previous = g_start.inverse() * aim_error;
  std::size_t previous_index = n;           // the previous point's candidate (n: the present aim)
  double remaining = plan.scratch.total();  // Z
  // Candidates whose discs overlap a chosen one's: within 2c (plus rounding), through G.
  const double overlap2 = (2.0 * c + 1e-9) * (2.0 * c + 1e-9);
  for (std::size_t k = 0; k < params.max_points && remaining > 0.0; ++k) {
    if (refreshed_at < 0.0 || elapsed - refreshed_at >= params.growth_refresh) {
      refresh();
    }
    for (std::size_t i = 0; i < n; ++i) {
      plan.mass_before[i + 1] = plan.mass_before[i] + plan.candidate_mass[i];
    }
    std::size_t best = n;
    double best_score = 0.0;
    double best_time = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (plan.candidate_mass[i] <= 0.0) {
        continue;
      }
      const auto [first, last] = swept(previous_index, i);
      const double m = plan.mass_before[last + 1] - plan.mass_before[first];
      const double time = estimated_move_time((g * (plan.candidates[i] - previous)).norm(), params);
      const double score = m / time;
      if (score > best_score) {
        best_score = score;
        best = i;
        best_time = time;
      }
    }
    if (best == n ||
        pd * plan.candidate_mass[best] / remaining < params.min_detection_probability) {
      break;
    }
    const Vec2 e = plan.candidates[best];
    const Vec2 moved = g * e;
    static_cast<void>(plan.point_errors.push_back(e));
    static_cast<void>(plan.point_probability.push_back(pd * plan.candidate_mass[best] / remaining));
    // Where the fiducial is relative to a base at b_hat + G e: R(-theta) (p_i - b_hat - G e).
    static_cast<void>(plan.search_points.push_back(
        rotate(-request.base_heading, request.fiducial - request.base_mean - moved)));
    // Plan as if it missed, at every candidate the move passes (unnormalised: Z carries the
    // normalisation).
    const auto [first, last] = swept(previous_index, best);
    for (std::size_t j = first; j <= last; ++j) {
      const Vec2 passed = g * plan.candidates[j];
      remaining -= pd * plan.scratch.observe_miss_unnormalised(through_g, passed, c, pd);
      for (std::size_t i = 0; i < n; ++i) {
        if ((g * plan.candidates[i] - passed).squaredNorm() <= overlap2) {
          plan.candidate_mass[i] = plan.scratch.disc_mass(through_g, g * plan.candidates[i], c);
        }
      }
    }
    previous_index = best;
    previous = e;
    elapsed += best_time;
  }
  if (plan.search_points.empty()) {
    return SearchStatus::kNoReachablePoint;
  }
  // eq. 7 and alg. 2
  return retime(plan.search_points, request.base_velocity, model, params.retiming, plan.retimed);
}

}  // namespace fidseek::search
