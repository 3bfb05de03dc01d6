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
// The argmax is exact but lazy: each candidate holds its mass or an upper bound on it (the
// disc's box of cells from a summed-area table, belief_grid.hpp, or its mass before a miss
// took weight from it), and a candidate is scored only where its bound could still beat the
// best score so far; tests/algorithms/search checks the choices against the exhaustive argmax
// (exhaustive_bayesian_plan.hpp). Medians on the project's 2-core VM, G growing as in hard.toml
// (tests/benchmarks): 24 points 69 us where the exhaustive plan took 631 us; the default 8
// points 31 us, the stochastic plan 19 us (BM_BayesianPlan, BM_StochasticPlan).

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/search/belief_grid.hpp"
#include "algorithms/search/iterative_retiming.hpp"
#include "algorithms/search/search_status.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <tuple>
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
  // At most the plan's capacity. A mission re-plans long before most plans run out: over a
  // hard.toml sweep (bayesian, 3 repetitions x 9 speeds, 411 plans of up to 24 points) a plan
  // reached a mean of 2.3 points, 399 of them at most 8. Plans of 8 found as many fiducials as
  // plans of 24 (hard.toml, 270 paired runs: +0.05 +- 0.06, t_i +0.01 +- 0.02 s; worn.toml
  // -0.01 +- 0.14) for a third of the planning.
  std::size_t max_points = 8;
  // A plan ends at a point less likely than this. The fiducial stays in reach for tens of
  // seconds and the arm has nothing better to do, so only a point that can hardly ever fire
  // ends the search: at 1e-3 a belief thinned out by long misses stopped every plan at once
  // and the arm stood idle for up to 12 s while the fiducial was in reach. 1e-6, paired over
  // 270 runs: bayesian-6dof +0.07 +- 0.09 fiducials in hard.toml, +0.03 +- 0.17 in
  // tilted.toml; bayesian -0.004 +- 0.013 in hard.toml.
  double min_detection_probability = 1e-6;
  // Move-time estimate for the ordering.
  double tool_speed = 0.25;        // m/s: 1 rad/s joints on a ~0.25 m lever
  double tool_acceleration = 1.0;  // m/s^2: 4 rad/s^2 on the same lever
  // s, > 0: with no settle a candidate at the tool's present aim takes no time and would score
  // without bound (m / 0), over and over, however often it has missed.
  double settle_time = 0.05;
  // How far the plan's estimated clock may run before the lattice's masses are recomputed
  // through the new G (s).
  double growth_refresh = 1.0;
  bool row_sweeps = true;  // score and miss a move along a row by every disc it passes
  RetimingParams retiming;
};

template <std::size_t GridSide = kBayesianGridSide, std::size_t Capacity = kBayesianPointCapacity>
struct BayesianPlan {
  BeliefGrid<GridSide> scratch;  // the belief if every point of the plan misses (unnormalised)
  typename BeliefGrid<GridSide>::AreaTable area{};  // the belief's summed areas (the bounds)
  FixedVector<Vec2, kBayesianCandidateCapacity> candidates;  // e_c, W
  // m_c (unnormalised) where mass_known, else an upper bound on it (see plan_bayesian_search).
  FixedVector<double, kBayesianCandidateCapacity> candidate_mass;
  std::array<bool, kBayesianCandidateCapacity> mass_known{};
  // Each candidate's place in the lattice, (column a, row b); rows hold consecutive candidates
  // in along-track order. lattice_index maps (a, b) back to the candidate, -1 where none is.
  FixedVector<int, kBayesianCandidateCapacity> candidate_row;
  FixedVector<int, kBayesianCandidateCapacity> candidate_column;
  std::array<int, kBayesianCandidateCapacity> lattice_index{};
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
         p.settle_time > 0.0 && std::isfinite(p.tool_speed) && std::isfinite(p.tool_acceleration) &&
         std::isfinite(p.settle_time) && p.growth_refresh > 0.0;
}

namespace detail {

// Triangular lattice about e = 0 in the error's own space at the plan's start (pitch q there),
// rows across the track sqrt(3)/2 q apart, every other row shifted by q / 2, mapped back into
// the belief's terms by G^-1 and kept where it falls inside the grid. (A belief carried from a
// missed fiducial describes the error at an earlier time, G > I: a lattice laid in its own
// terms would open gaps between the discs.) Each kept candidate's lattice column a and row b,
// |a|, |b| <= kLatticeHalfSide, go to the `places` given (either may be null).
// Belief: a BeliefGrid or a TiltBelief (heading, half extents, contains).
inline constexpr int kLatticeHalfSide = static_cast<int>(kBayesianCandidateSide / 2);
struct LatticePlaces {
  FixedVector<int, kBayesianCandidateCapacity>* rows = nullptr;
  FixedVector<int, kBayesianCandidateCapacity>* columns = nullptr;
};
template <typename Belief>
void lay_candidates(const Belief& belief, double pitch, const Mat2& g,
                    FixedVector<Vec2, kBayesianCandidateCapacity>& candidates,
                    const LatticePlaces& places = {}) {
  constexpr double kHalfSide = static_cast<double>(kLatticeHalfSide);
  const double row = 0.5 * std::sqrt(3.0) * pitch;
  const double stretch = std::max(1.0, g.norm());  // Frobenius norm: bounds the operator norm
  const double half_u = belief.half_extent_u();
  const double half_w = belief.half_extent_w();
  const double nu = std::min(kHalfSide, std::floor(stretch * half_u / pitch));
  const double nw = std::min(kHalfSide, std::floor(stretch * half_w / row));
  // G^-1 R(theta) takes a lattice point into the belief's terms, R(-theta) those into the
  // grid's track axes (the rotations of geometry.hpp and BeliefGrid::contains, computed once).
  const double c = std::cos(belief.heading());
  const double s = std::sin(belief.heading());
  Mat2 to_world;
  to_world << c, -s, s, c;
  const Mat2 back = g.inverse() * to_world;
  for (double b = -nw; b <= nw; b += 1.0) {
    const double shift = std::fmod(std::abs(b), 2.0) == 1.0 ? 0.5 * pitch : 0.0;
    for (double a = -nu; a <= nu; a += 1.0) {
      const Vec2 e = back * Vec2(a * pitch + shift, b * row);
      const double u = c * e.x() + s * e.y();
      const double w = -s * e.x() + c * e.y();
      if (std::abs(u) <= half_u && std::abs(w) <= half_w) {
        static_cast<void>(candidates.push_back(e));
        if (places.rows != nullptr) {
          static_cast<void>(places.rows->push_back(static_cast<int>(b)));
        }
        if (places.columns != nullptr) {
          static_cast<void>(places.columns->push_back(static_cast<int>(a)));
        }
      }
    }
  }
}

// The slot of lattice place (a, b) in BayesianPlan::lattice_index.
[[nodiscard]] inline std::size_t lattice_slot(int a, int b) {
  constexpr int kSide = static_cast<int>(kBayesianCandidateSide);
  const int slot = (b + kLatticeHalfSide) * kSide + a + kLatticeHalfSide;
  return static_cast<std::size_t>(slot);
}

// The lattice place nearest the lattice coordinates l (pitch q, rows row_spacing apart, odd
// rows shifted by q / 2); false outside the lattice's +- kLatticeHalfSide.
[[nodiscard]] inline bool nearest_lattice_place(const Vec2& l, double pitch, double row_spacing,
                                                int& a, int& b) {
  const double row = std::round(l.y() / row_spacing);
  const double shift = std::fmod(std::abs(row), 2.0) == 1.0 ? 0.5 * pitch : 0.0;
  const double column = std::round((l.x() - shift) / pitch);
  const auto side = static_cast<double>(kLatticeHalfSide);
  if (!(std::abs(column) <= side && std::abs(row) <= side)) {
    return false;
  }
  a = static_cast<int>(column);
  b = static_cast<int>(row);
  return true;
}

// The index range [first, last] of the lattice row holding candidate i (rows hold consecutive
// candidates).
template <std::size_t N>
[[nodiscard]] std::pair<std::size_t, std::size_t> row_span(const FixedVector<int, N>& rows,
                                                           std::size_t i) {
  std::size_t first = i;
  while (first > 0 && rows[first - 1] == rows[i]) {
    --first;
  }
  std::size_t last = i;
  while (last + 1 < rows.size() && rows[last + 1] == rows[i]) {
    ++last;
  }
  return {first, last};
}

// A bound on a mass with a few ulps of slack for the summed-area table's rounding: a candidate
// is left unscored only where slack(bound) falls below what would win.
[[nodiscard]] inline double bound_slack(double bound) { return bound * (1.0 + 1e-9) + 1e-15; }

// sigma_max and sigma_min of a 2 x 2 matrix, from its Frobenius norm and determinant.
[[nodiscard]] inline std::pair<double, double> singular_values(const Mat2& m) {
  const double f2 = m.squaredNorm();
  const double d = std::abs(m.determinant());
  const double root = std::sqrt(std::max(0.0, f2 * f2 - 4.0 * d * d));
  return {std::sqrt(0.5 * (f2 + root)), std::sqrt(std::max(0.0, 0.5 * (f2 - root)))};
}

}  // namespace detail

template <std::size_t GridSide, std::size_t Capacity, typename Model>
[[nodiscard]] SearchStatus plan_bayesian_search(const BayesianSearchRequest& request,
                                                const BayesianSearchParams& params,
                                                const BeliefGrid<GridSide>& belief, Model& model,
                                                BayesianPlan<GridSide, Capacity>& plan) {
  using Grid = BeliefGrid<GridSide>;
  plan.candidates.clear();
  plan.candidate_mass.clear();
  plan.candidate_row.clear();
  plan.candidate_column.clear();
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
  const double row_spacing = 0.5 * std::sqrt(3.0) * pitch;
  plan.scratch = belief;
  belief.fill_area_table(plan.area);
  const Mat2 g_start = request.growth.map(request.tau);
  if (!g_start.allFinite() || !(std::abs(g_start.determinant()) > 0.0)) {
    return SearchStatus::kNotFinite;
  }
  const Mat2 start_inverse = g_start.inverse();
  detail::lay_candidates(belief, pitch, g_start, plan.candidates,
                         {&plan.candidate_row, &plan.candidate_column});
  const std::size_t n = plan.candidates.size();
  plan.lattice_index.fill(-1);
  using detail::lattice_slot;
  using detail::singular_values;
  for (std::size_t i = 0; i < n; ++i) {
    plan.lattice_index[lattice_slot(plan.candidate_column[i], plan.candidate_row[i])] =
        static_cast<int>(i);
    static_cast<void>(plan.candidate_mass.push_back(0.0));
  }
  // The masses are kept lazily, each either known (m_c exactly) or an upper bound on m_c; a
  // point is scored exactly only where its bound could still beat the best score so far, which
  // chooses the points the exhaustive argmax would (tests/algorithms/search: the plan against
  // the exhaustive one). Bounds: a disc's cell box read from the summed-area table of the
  // belief the plan started from (weights only fall while the plan assumes misses), or a mass
  // the candidate had before a miss took weight from its disc or before G shrank it.
  using detail::bound_slack;
  double elapsed = 0.0;
  double refreshed_at = -1.0;
  Mat2 g = Mat2::Identity();
  double lattice_shrink = 1.0;  // sigma_min(G G_start^-1): how close lattice points come now
  typename Grid::DiscMap through_g;
  const auto known_mass = [&](std::size_t i) {
    if (!plan.mass_known[i]) {
      plan.candidate_mass[i] = plan.scratch.disc_mass(through_g, g * plan.candidates[i], c);
      plan.mass_known[i] = true;
    }
    return plan.candidate_mass[i];
  };
  // G at the time the k-th point is tested, moved on whenever the plan's estimated clock has
  // run growth_refresh since the last time. Where every disc through the new G lies inside its
  // disc through the old (sigma_max(G_old G_new^-1) <= 1) the old masses stay bounds;
  // elsewhere the bounds are read from the table again.
  const double cos_h = std::cos(belief.heading());  // R(-theta) e: a candidate's track axes
  const double sin_h = std::sin(belief.heading());
  const auto refresh = [&] {
    const Mat2 g_old = g;
    const bool first = refreshed_at < 0.0;
    g = request.growth.map(request.tau + elapsed);
    through_g = plan.scratch.disc_map(g);
    lattice_shrink = singular_values(g * start_inverse).second;
    const bool shrunk = !first && singular_values(g_old * g.inverse()).first <= 1.0;
    for (std::size_t i = 0; i < n && !shrunk; ++i) {
      const Vec2& e = plan.candidates[i];
      plan.candidate_mass[i] = plan.scratch.disc_mass_bound(
          plan.area, through_g, Vec2(cos_h * e.x() + sin_h * e.y(), cos_h * e.y() - sin_h * e.x()),
          c);
    }
    std::fill_n(plan.mass_known.begin(), n, false);
    refreshed_at = elapsed;
  };
  // The error the present aim covers, in the lattice's terms: G e_0 = p_i - b_hat - R g_B.
  const Vec2 aim_error =
      request.fiducial - request.base_mean - rotate(request.base_heading, request.tool_ground);
  Vec2 previous = start_inverse * aim_error;
  // The candidate whose row a sweep starts along: the previous point's, and for the first point
  // the lattice place nearest the present aim (the aim lies in its disc), so that a plan begun
  // where the last one ended sweeps on (n: none, the aim outside the lattice).
  std::size_t previous_index = n;
  int seed_a = 0;
  int seed_b = 0;
  if (detail::nearest_lattice_place(rotate(-belief.heading(), aim_error), pitch, row_spacing,
                                    seed_a, seed_b)) {
    const int seed = plan.lattice_index[lattice_slot(seed_a, seed_b)];
    previous_index = seed >= 0 ? static_cast<std::size_t>(seed) : n;
  }
  double remaining = plan.scratch.total();  // Z
  // Candidates whose discs overlap a chosen one's: within 2c (plus rounding), through G.
  const double overlap = 2.0 * c + 1e-9;
  const double overlap2 = overlap * overlap;
  for (std::size_t k = 0; k < params.max_points && remaining > 0.0; ++k) {
    if (refreshed_at < 0.0 || elapsed - refreshed_at >= params.growth_refresh) {
      refresh();
    }
    std::size_t best = n;
    double best_score = 0.0;
    double best_time = 0.0;
    // The exhaustive argmax's choice: the first index of the highest score.
    const auto consider = [&](std::size_t i, double m, double time) {
      const double score = m / time;
      if (score > best_score || (score == best_score && score > 0.0 && i < best)) {
        best_score = score;
        best = i;
        best_time = time;
      }
    };
    const auto move_time = [&](std::size_t i) {
      return estimated_move_time((g * (plan.candidates[i] - previous)).norm(), params);
    };
    // Row sweeps: from the previous point outward along its row, the swept mass the sum of the
    // discs passed; a direction is left once no farther candidate could beat the best.
    std::size_t row_first = n;  // the previous point's row, [row_first, row_last]
    std::size_t row_last = n;
    const bool sweeping = params.row_sweeps && previous_index < n;
    // How far the tool is from its row's candidate (zero once it has reached a planned point).
    const double offset =
        previous_index < n ? (g * (plan.candidates[previous_index] - previous)).norm() : 0.0;
    if (previous_index < n && known_mass(previous_index) > 0.0) {
      consider(previous_index, plan.candidate_mass[previous_index], move_time(previous_index));
    }
    if (sweeping) {
      std::tie(row_first, row_last) = detail::row_span(plan.candidate_row, previous_index);
      for (const int step : {1, -1}) {
        const std::size_t end = step > 0 ? row_last : row_first;
        if (end == previous_index) {
          continue;
        }
        // The move time grows along the row from the first candidate out when the tool's
        // nearest point on the row lies before it (k* <= 1 in steps of the row): then the
        // direction may be left early.
        const Vec2 from = g * plan.candidates[previous_index];
        const Vec2 along =
            g * plan.candidates[step > 0 ? previous_index + 1 : previous_index - 1] - from;
        const bool growing = (g * previous - from).dot(along) <= along.squaredNorm();
        double rest = 0.0;  // bounds on the discs beyond the one reached
        for (std::size_t i = previous_index; i != end;) {
          i = step > 0 ? i + 1 : i - 1;
          rest += plan.candidate_mass[i];
        }
        double swept = 0.0;
        for (std::size_t i = previous_index; i != end;) {
          i = step > 0 ? i + 1 : i - 1;
          const double time = move_time(i);
          if (growing && bound_slack(swept + rest) < best_score * time) {
            break;  // every farther candidate is slower still and sweeps at most this
          }
          rest -= plan.candidate_mass[i];
          const double m = known_mass(i);
          swept += m;
          if (m > 0.0) {
            consider(i, swept, time);
          }
        }
      }
    }
    // Every other candidate, single: its move is at least one row (sweeping) or zero long.
    const double floor_time = estimated_move_time(
        sweeping
            ? std::max(0.0, lattice_shrink * row_spacing * (1.0 - 1e-9) - offset * (1.0 + 1e-9))
            : 0.0,
        params);
    for (std::size_t i = 0; i < n; ++i) {
      if (i >= row_first && i <= row_last) {
        continue;
      }
      const double bound = bound_slack(plan.candidate_mass[i]);
      if (!(bound > 0.0) || bound < best_score * floor_time) {
        continue;
      }
      const double time = move_time(i);
      if (bound < best_score * time) {
        continue;
      }
      const double m = known_mass(i);
      if (m > 0.0) {
        consider(i, m, time);
      }
    }
    if (best == n || pd * known_mass(best) / remaining < params.min_detection_probability) {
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
    // normalisation); a disc overlapping a missed one keeps its mass as a bound.
    std::size_t first = best;
    std::size_t last = best;
    if (sweeping && best >= row_first && best <= row_last && best != previous_index) {
      first = best > previous_index ? previous_index + 1 : best;
      last = best > previous_index ? best : previous_index - 1;
    }
    // Lattice neighbours within the overlap distance: ||M (l_i - l_j)|| <= 2c needs
    // ||l_i - l_j|| <= 2c / sigma_min(M), l the lattice points.
    const double reach = overlap / lattice_shrink;
    const int row_reach = static_cast<int>(std::floor(reach / row_spacing));
    const int column_reach = static_cast<int>(std::ceil(reach / pitch + 0.5));
    for (std::size_t j = first; j <= last; ++j) {
      const Vec2 passed = g * plan.candidates[j];
      remaining -= pd * plan.scratch.observe_miss_unnormalised(through_g, passed, c, pd);
      for (int b = plan.candidate_row[j] - row_reach; b <= plan.candidate_row[j] + row_reach; ++b) {
        if (b < -detail::kLatticeHalfSide || b > detail::kLatticeHalfSide) {
          continue;
        }
        for (int a = plan.candidate_column[j] - column_reach;
             a <= plan.candidate_column[j] + column_reach; ++a) {
          if (a < -detail::kLatticeHalfSide || a > detail::kLatticeHalfSide) {
            continue;
          }
          const int i = plan.lattice_index[lattice_slot(a, b)];
          if (i >= 0 && (g * plan.candidates[static_cast<std::size_t>(i)] - passed).squaredNorm() <=
                            overlap2) {
            plan.mass_known[static_cast<std::size_t>(i)] = false;
          }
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
