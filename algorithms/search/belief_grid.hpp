#pragma once
// The `bayesian` search's belief: a fixed grid of probability mass over the base's position
// error e = b - b_hat in W (true base position minus the filter's prediction), so that a
// fiducial's position relative to the base is p_i - b_hat - e.
//
//   BeliefGrid<64> belief;
//   belief.reset(predicted_cov, heading, params);      // prior N(0, Sigma(t|t-1)), eq. 3
//   belief.observe_miss(p_i - aim_world, c, p_d);     // a point that did not fire
//   const double m = belief.disc_mass(e_c, c);        // P(a beam aimed at p_i - e_c fires)
//
// Detection model (the collimator's optics, DESIGN.md): a vertical beam of radius r_b fires
// the sensor iff it enters the tube within c = R - r_b of its axis, R the inner radius. A beam
// aimed at ground point g (believed, W) truly lands at g + e, so it fires iff
// ||e - (p_i - g)|| <= c: the hypotheses inside the disc of radius c about p_i - g. A point
// inside the disc still fails with probability 1 - p_d (edge of the aperture, tool tilt from the
// joints' offsets, the sensor's response during a short dwell).
//
// Negative information (Bayes' rule, Stone's "Theory of Optimal Search" sec. 2.2): after a miss
// at g, w(e) <- w(e) (1 - p_d [e in disc]) / (1 - p_d m), m the disc's prior mass.
//
// The grid has N x N cells, its axes along (u) and across (w) the track at `heading`, spanning
// +- extent_sigmas standard deviations of the prior's wide component per axis (at least
// min_cell per cell). Weights are
// kept normalised to a total of 1 over the grid. Nothing here allocates.

#include "algorithms/common/geometry.hpp"
#include "algorithms/search/search_status.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace fidseek::search {

// The prior is a scale mixture, (1 - eps) N(0, Sigma) + eps N(0, kappa^2 Sigma): the robot's
// error figures are one-sigma guesses from spec sheets, and a world worse than the guess must
// still be findable (a plain Gaussian puts a 3.7-sigma error at 1e-3 of the peak density,
// behind a hundred re-visits of the centre).
// How the base's position error moves while the belief is held: under the constant-velocity
// model the error at time tau after the filter's last update is e(tau) = e_p + tau e_v, with
// (e_p, e_v) ~ N(0, [P_pp P_pv; P_vp P_vv]). The belief is over e(tau_b), tau_b the time it was
// started at; the best linear predictor of e(tau) from it is
//   e(tau) = G(tau) e(tau_b),  G(tau) = C(tau, tau_b) P(tau_b)^-1,
//   C(tau, tau_b) = P_pp + tau_b P_pv + tau P_vp + tau tau_b P_vv,  P(tau_b) = C(tau_b, tau_b),
// (G(tau_b) = I), so a belief about where the base was when the search started says where it
// is seconds later, when a slow base's error keeps growing (a 3 % speed-scale error at 3 cm/s
// moves it by 1 mm per second, a fifth of the detection radius).
struct ErrorGrowth {
  Mat2 pp = Mat2::Zero();   // m^2
  Mat2 pv = Mat2::Zero();   // m^2/s
  Mat2 vv = Mat2::Zero();   // m^2/s^2
  double belief_tau = 0.0;  // tau_b (s)

  [[nodiscard]] Mat2 cross(double tau) const {
    return pp + belief_tau * pv + tau * pv.transpose() + tau * belief_tau * vv;
  }
  // G(tau); the identity when P(tau_b) is singular.
  [[nodiscard]] Mat2 map(double tau) const {
    const Mat2 at_belief = cross(belief_tau);
    const double det = at_belief.determinant();
    if (!(det > 0.0) || !std::isfinite(det)) {
      return Mat2::Identity();
    }
    return cross(tau) * at_belief.inverse();
  }
};

struct BeliefGridParams {
  double extent_sigmas = 3.0;  // half-width per track axis, in wide-component sigmas
  double min_cell = 0.001;     // m: the finest cell side
  double tail_weight = 0.2;    // eps
  double tail_scale = 2.5;     // kappa
};

// A belief's weights as sums over its cells, for reports: w, sum of w e, sum of w e e^T (W).
struct WeightSums {
  double total = 0.0;
  Vec2 first = Vec2::Zero();
  Mat2 second = Mat2::Zero();
};
// Mean and covariance of what a belief holds, normalised: the moments of what the misses have
// left, not a Gaussian fitted to it. Zero mean and covariance for a belief with no mass.
struct BeliefMoments {
  double total = 0.0;              // sum of the weights (1 for a normalised belief)
  Vec2 mean = Vec2::Zero();        // E[e], W (m)
  Mat2 covariance = Mat2::Zero();  // Cov[e] = S / w - m m^T, W (m^2)
};
[[nodiscard]] inline BeliefMoments moments_of(const WeightSums& sums) {
  BeliefMoments m;
  m.total = sums.total;
  if (sums.total > 0.0) {
    m.mean = sums.first / sums.total;
    m.covariance = sums.second / sums.total - m.mean * m.mean.transpose();
  }
  return m;
}

template <std::size_t N>
class BeliefGrid {
 public:
  static constexpr std::size_t kSide = N;

  // Prior N(0, covariance) (W, m^2) on the grid aligned with `heading`. Every argument is
  // checked, and the prior's total computed, before anything is stored: a refused reset leaves
  // the belief as it was.
  [[nodiscard]] SearchStatus reset(const Mat2& covariance, double heading,
                                   const BeliefGridParams& params) {
    if (!covariance.allFinite() || !std::isfinite(heading) || !(params.extent_sigmas > 0.0) ||
        !(params.min_cell > 0.0) || !(params.tail_weight >= 0.0 && params.tail_weight < 1.0) ||
        !(params.tail_scale >= 1.0)) {
      return SearchStatus::kInvalidParameters;
    }
    // The covariance in the track frame: Sigma_t = R(-theta) Sigma R(theta).
    const double c = std::cos(heading);
    const double s = std::sin(heading);
    Mat2 r;
    r << c, -s, s, c;
    const Mat2 track = r.transpose() * covariance * r;
    const double det = track(0, 0) * track(1, 1) - track(0, 1) * track(1, 0);
    if (!(track(0, 0) > 0.0) || !(track(1, 1) > 0.0) || !(det > 0.0)) {
      return SearchStatus::kCovarianceNotPositive;
    }
    const double n = static_cast<double>(N);
    const double wide = params.tail_weight > 0.0 ? params.tail_scale : 1.0;
    const double cell_u =
        std::max(params.min_cell, 2.0 * params.extent_sigmas * wide * std::sqrt(track(0, 0)) / n);
    const double cell_w =
        std::max(params.min_cell, 2.0 * params.extent_sigmas * wide * std::sqrt(track(1, 1)) / n);
    // Density at each cell centre (uniform cells: mass proportional to density). The wide
    // component's density is kappa^-2 exp(-q / (2 kappa^2)) for the same quadratic form q.
    const double iuu = track(1, 1) / det;
    const double iww = track(0, 0) / det;
    const double iuw = -track(0, 1) / det;
    const double k2 = params.tail_scale * params.tail_scale;
    const double core = 1.0 - params.tail_weight;
    const double tail = params.tail_weight / k2;
    const auto density = [&](std::size_t i, std::size_t j) {
      const double u = centre(i, cell_u);
      const double w = centre(j, cell_w);
      const double q = iuu * u * u + 2.0 * iuw * u * w + iww * w * w;
      return core * std::exp(-0.5 * q) + tail * std::exp(-0.5 * q / k2);
    };
    // Two passes, so that a prior with no mass on the grid is refused before it is stored.
    double total = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      for (std::size_t j = 0; j < N; ++j) {
        total += density(i, j);
      }
    }
    if (!(total > 0.0) || !std::isfinite(total)) {
      return SearchStatus::kNotFinite;
    }
    heading_ = heading;
    cell_u_ = cell_u;
    cell_w_ = cell_w;
    inverse_cell_u_ = 1.0 / cell_u;
    inverse_cell_w_ = 1.0 / cell_w;
    const double normaliser = 1.0 / total;
    for (std::size_t i = 0; i < N; ++i) {
      for (std::size_t j = 0; j < N; ++j) {
        weights_[i * N + j] = density(i, j) * normaliser;
      }
    }
    return SearchStatus::kOk;
  }

  // What for_disc needs of a map G, computed once for many discs (the planner's hot loop).
  struct DiscMap {
    bool valid = false;
    Mat2 to_track_inverse = Mat2::Identity();  // H = R(-theta) G^-1
    Mat2 track_map = Mat2::Identity();         // G R(theta): track cell -> mapped W error
    double reach_u = 0.0;                      // ||row u of H||, per metre of radius
    double reach_w = 0.0;
  };
  [[nodiscard]] DiscMap disc_map(const Mat2& map) const {
    DiscMap d;
    const double det = map.determinant();
    if (!map.allFinite() || !(std::abs(det) > 0.0)) {
      return d;
    }
    const double c = std::cos(heading_);
    const double s = std::sin(heading_);
    Mat2 to_track;  // R(-theta)
    to_track << c, s, -s, c;
    d.to_track_inverse = to_track * map.inverse();
    d.track_map = map * to_track.transpose();
    d.reach_u = d.to_track_inverse.row(0).norm();
    d.reach_w = d.to_track_inverse.row(1).norm();
    d.valid = true;
    return d;
  }
  [[nodiscard]] double disc_mass(const DiscMap& map, const Vec2& centre, double radius) const {
    double mass = 0.0;
    for_disc(map, centre, radius, [&](std::size_t k) { mass += weights_[k]; });
    return mass;
  }
  double observe_miss_unnormalised(const DiscMap& map, const Vec2& centre, double radius,
                                   double detection_probability) {
    double before = 0.0;
    const double keep = 1.0 - detection_probability;
    for_disc(map, centre, radius, [&](std::size_t k) {
      before += weights_[k];
      weights_[k] *= keep;
    });
    return before;
  }

  // Calls f(k, G e) for every cell k whose centre e (W) the map carries within radius of
  // centre, scanning the cells of disc_box row by row (the order every disc sum here uses).
  template <typename F>
  void for_disc_points(const DiscMap& map, const Vec2& centre, double radius, F&& f) const {
    const CellBox box = disc_box(map, centre, radius);
    if (box.empty()) {
      return;
    }
    const Mat2& track_map = map.track_map;
    const double r2 = radius * radius;
    for (std::size_t i = box.i0; i < box.i1; ++i) {
      const double u = centre_u(i);
      for (std::size_t j = box.j0; j < box.j1; ++j) {
        const Vec2 e = track_map * Vec2(u, centre_w(j));
        if ((e - centre).squaredNorm() <= r2) {
          f(i * N + j, e);
        }
      }
    }
  }
  [[nodiscard]] double weight(std::size_t k) const { return weights_[k]; }

  // A lens: the hypotheses the map carries within `radius` of both `centre` and `second` (a
  // tilted beam and a tilted tube, tilt_belief.hpp: the beam must cross the reflector's and the
  // opening's discs).
  [[nodiscard]] double lens_mass(const DiscMap& map, const Vec2& centre, const Vec2& second,
                                 double radius) const {
    double mass = 0.0;
    for_lens(map, centre, second, radius,
             [&](std::size_t k, double share) { mass += share * weights_[k]; });
    return mass;
  }
  // The same update; when `sum` is given (a grid holding the sum of a joint belief's layers)
  // the weight taken from each cell is taken from the sum's cell too.
  double observe_miss_lens_unnormalised(const DiscMap& map, const Vec2& centre, const Vec2& second,
                                        double radius, double detection_probability,
                                        BeliefGrid* sum = nullptr) {
    double before = 0.0;
    for_lens(map, centre, second, radius, [&](std::size_t k, double share) {
      before += share * weights_[k];
      const double taken = weights_[k] * detection_probability * share;
      if (sum != nullptr) {
        sum->weights_[k] -= taken;
      }
      weights_[k] -= taken;
    });
    return before;
  }
  // Every weight times `factor` (a layer of a joint belief takes its prior share this way).
  void scale_by(double factor) { scale(factor); }
  // Adds another grid's weights cell by cell; both must come from the same reset (the layers
  // of a joint belief, tilt_belief.hpp).
  void accumulate(const BeliefGrid& other) {
    for (std::size_t k = 0; k < N * N; ++k) {
      weights_[k] += other.weights_[k];
    }
  }

  // The cells [i0, i1) x [j0, j1) (along x across) holding every cell centre e the map carries
  // within radius of centre: the bounding box, in track coordinates, of the ellipse
  // {G^-1 (centre + radius n) : ||n|| <= 1}. for_disc scans it.
  struct CellBox {
    std::size_t i0 = 0;
    std::size_t i1 = 0;
    std::size_t j0 = 0;
    std::size_t j1 = 0;
    [[nodiscard]] bool empty() const { return i0 >= i1 || j0 >= j1; }
  };
  [[nodiscard]] CellBox disc_box(const DiscMap& map, const Vec2& centre, double radius) const {
    CellBox box;
    if (!map.valid || !centre.allFinite() || !(radius > 0.0)) {
      return box;
    }
    const Vec2 t = map.to_track_inverse * centre;
    const double reach_u = radius * map.reach_u;
    const double reach_w = radius * map.reach_w;
    const double half = 0.5 * static_cast<double>(N);
    const auto first = [half](double x, double cell) {
      return static_cast<std::size_t>(
          std::clamp(std::ceil(x / cell + half - 0.5), 0.0, static_cast<double>(N)));
    };
    const auto end = [half](double x, double cell) {
      return static_cast<std::size_t>(
          std::clamp(std::floor(x / cell + half - 0.5) + 1.0, 0.0, static_cast<double>(N)));
    };
    box.i0 = first(t.x() - reach_u, cell_u_);
    box.i1 = end(t.x() + reach_u, cell_u_);
    box.j0 = first(t.y() - reach_w, cell_w_);
    box.j1 = end(t.y() + reach_w, cell_w_);
    return box;
  }

  // A summed-area table of the weights: entry (i, j) of the (N + 1) x (N + 1) table is the sum
  // of the cells [0, i) x [0, j). box_mass reads a disc's box from it in four lookups: an upper
  // bound on the disc's mass for as long as no weight has grown since the table was filled
  // (a miss only takes weight away), a few ulps of rounding aside.
  using AreaTable = std::array<double, (N + 1) * (N + 1)>;
  void fill_area_table(AreaTable& table) const {
    for (std::size_t j = 0; j <= N; ++j) {
      table[j] = 0.0;
    }
    for (std::size_t i = 0; i < N; ++i) {
      double row = 0.0;
      table[(i + 1) * (N + 1)] = 0.0;
      for (std::size_t j = 0; j < N; ++j) {
        row += weights_[i * N + j];
        table[(i + 1) * (N + 1) + j + 1] = table[i * (N + 1) + j + 1] + row;
      }
    }
  }
  // An upper bound on disc_mass(map, centre, radius) from a table filled since the last weight
  // grew: the sum over a box of cells a hair (1 nm) wider than disc_box's, its edges found
  // without a division or a libm call (the planner's bound for every candidate). `track` is the
  // disc's centre in track coordinates, R(-theta) G^-1 centre: R(-theta) e_c for a candidate
  // e_c the map carries.
  [[nodiscard]] double disc_mass_bound(const AreaTable& table, const DiscMap& map,
                                       const Vec2& track, double radius) const {
    if (!map.valid || !track.allFinite() || !(radius > 0.0)) {
      return 0.0;
    }
    constexpr double kMargin = 1e-9;  // m
    const double half = 0.5 * static_cast<double>(N) - 0.5;
    const double reach_u = radius * map.reach_u + kMargin;
    const double reach_w = radius * map.reach_w + kMargin;
    // floor and ceil of x clamped to [-1, N + 1]; the clamp keeps the conversion in range.
    const auto clamped = [](double x) { return std::clamp(x, -1.0, static_cast<double>(N) + 1.0); };
    const auto index_floor = [&](double x) {
      const double v = clamped(x);
      const auto whole = static_cast<long>(v);
      return static_cast<double>(whole) > v ? whole - 1 : whole;
    };
    const auto index_ceil = [&](double x) {
      const double v = clamped(x);
      const auto whole = static_cast<long>(v);
      return static_cast<double>(whole) < v ? whole + 1 : whole;
    };
    const auto to_index = [](long i) {
      return static_cast<std::size_t>(std::clamp(i, 0L, static_cast<long>(N)));
    };
    CellBox box;
    box.i0 = to_index(index_ceil((track.x() - reach_u) * inverse_cell_u_ + half));
    box.i1 = to_index(index_floor((track.x() + reach_u) * inverse_cell_u_ + half) + 1);
    box.j0 = to_index(index_ceil((track.y() - reach_w) * inverse_cell_w_ + half));
    box.j1 = to_index(index_floor((track.y() + reach_w) * inverse_cell_w_ + half) + 1);
    return box_mass(table, box);
  }
  [[nodiscard]] static double box_mass(const AreaTable& table, const CellBox& box) {
    if (box.empty()) {
      return 0.0;
    }
    constexpr std::size_t kStride = N + 1;
    return table[box.i1 * kStride + box.j1] - table[box.i0 * kStride + box.j1] -
           table[box.i1 * kStride + box.j0] + table[box.i0 * kStride + box.j0];
  }

  // Mass of the hypotheses within `radius` of `centre` (an error e in W).
  [[nodiscard]] double disc_mass(const Vec2& centre, double radius) const {
    return disc_mass(Mat2::Identity(), centre, radius);
  }
  // The same for hypotheses e the map G carries into the disc: ||G e - centre|| <= radius.
  [[nodiscard]] double disc_mass(const Mat2& map, const Vec2& centre, double radius) const {
    return disc_mass(disc_map(map), centre, radius);
  }

  // Negative information: a beam aimed so that it fires for the errors within `radius` of
  // `centre` did not fire. Returns the disc's mass before the update (m above).
  double observe_miss(const Vec2& centre, double radius, double detection_probability) {
    return observe_miss(Mat2::Identity(), centre, radius, detection_probability);
  }
  double observe_miss(const Mat2& map, const Vec2& centre, double radius,
                      double detection_probability) {
    const double before = observe_miss_unnormalised(map, centre, radius, detection_probability);
    const double remaining = 1.0 - detection_probability * before;
    if (remaining > 0.0) {
      scale(1.0 / remaining);
    }
    return before;
  }

  // The same without renormalising: the total drops by p_d m (the planner's scratch copy keeps
  // the normaliser itself). Returns m.
  double observe_miss_unnormalised(const Mat2& map, const Vec2& centre, double radius,
                                   double detection_probability) {
    return observe_miss_unnormalised(disc_map(map), centre, radius, detection_probability);
  }

  // The error e (W) at the centre of cell (i, j).
  [[nodiscard]] Vec2 cell_error(std::size_t i, std::size_t j) const {
    return rotate(heading_, Vec2(centre_u(i), centre_w(j)));
  }
  [[nodiscard]] double weight(std::size_t i, std::size_t j) const { return weights_[i * N + j]; }
  [[nodiscard]] double total() const {
    double sum = 0.0;
    for (const double w : weights_) {
      sum += w;
    }
    return sum;
  }
  // The belief's mean (W), for reports: sum of w e (the mean itself while the total is 1).
  [[nodiscard]] Vec2 mean() const {
    Vec2 m = Vec2::Zero();
    for (std::size_t i = 0; i < N; ++i) {
      for (std::size_t j = 0; j < N; ++j) {
        m += weights_[i * N + j] * cell_error(i, j);
      }
    }
    return m;
  }
  // Adds its weights' sums to `sums`, one pass over the cells (for reports).
  void accumulate_sums(WeightSums& sums) const {
    for (std::size_t i = 0; i < N; ++i) {
      for (std::size_t j = 0; j < N; ++j) {
        const double w = weights_[i * N + j];
        const Vec2 e = cell_error(i, j);
        sums.total += w;
        sums.first += w * e;
        sums.second += w * (e * e.transpose());
      }
    }
  }
  [[nodiscard]] BeliefMoments moments() const {
    WeightSums sums;
    accumulate_sums(sums);
    return moments_of(sums);
  }
  [[nodiscard]] double cell_u() const { return cell_u_; }
  [[nodiscard]] double cell_w() const { return cell_w_; }
  [[nodiscard]] double heading() const { return heading_; }
  // Whether an error e (W) lies inside the grid.
  [[nodiscard]] bool contains(const Vec2& e) const {
    const Vec2 t = rotate(-heading_, e);
    return std::abs(t.x()) <= half_extent_u() && std::abs(t.y()) <= half_extent_w();
  }
  // Half-widths of the grid along and across the track (m).
  [[nodiscard]] double half_extent_u() const { return 0.5 * cell_u_ * static_cast<double>(N); }
  [[nodiscard]] double half_extent_w() const { return 0.5 * cell_w_ * static_cast<double>(N); }

 private:
  // The centre of cell i along an axis of cells of side `cell`, the grid centred on 0.
  [[nodiscard]] static double centre(std::size_t i, double cell) {
    return (static_cast<double>(i) + 0.5 - 0.5 * static_cast<double>(N)) * cell;
  }
  [[nodiscard]] double centre_u(std::size_t i) const { return centre(i, cell_u_); }
  [[nodiscard]] double centre_w(std::size_t j) const { return centre(j, cell_w_); }
  void scale(double factor) {
    for (double& w : weights_) {
      w *= factor;
    }
  }
  // The cells of the lens {||G e - centre|| <= r, ||G e - second|| <= r}: f(k, 1) for every
  // cell whose centre lies in both discs (the cell-centre rule of for_disc; a cell-share rule
  // was measured and searched worse: 3.18 against 3.84 fiducials in the tilted world).
  template <typename F>
  void for_lens(const DiscMap& map, const Vec2& centre, const Vec2& second, double radius,
                F&& f) const {
    if (!second.allFinite()) {
      return;
    }
    const double r2 = radius * radius;
    for_disc(map, centre, radius, [&](std::size_t k) {
      if ((map.track_map * Vec2(centre_u(k / N), centre_w(k % N)) - second).squaredNorm() <= r2) {
        f(k, 1.0);
      }
    });
  }
  // Calls f(k) for every cell whose centre e (W) the map carries within radius of centre:
  // ||G e - centre|| <= radius.
  template <typename F>
  void for_disc(const DiscMap& map, const Vec2& centre, double radius, F&& f) const {
    for_disc_points(map, centre, radius, [&](std::size_t k, const Vec2&) { f(k); });
  }

  std::array<double, N * N> weights_{};
  double cell_u_ = 0.001;
  double cell_w_ = 0.001;
  double inverse_cell_u_ = 1000.0;
  double inverse_cell_w_ = 1000.0;
  double heading_ = 0.0;
};

}  // namespace fidseek::search
