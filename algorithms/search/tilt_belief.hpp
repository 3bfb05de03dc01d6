#pragma once
// The `bayesian-6dof` search's belief (issue 12): a fixed grid over the base's position error e
// (as belief_grid.hpp) and the tube's lean tau (tool_aim.hpp's convention, W), stored as one
// position layer per lean class:
//
//   TiltBelief<64, 11> belief;                           // ~4 MB: heap, at start-up
//   belief.reset(predicted_cov, heading, params, prior); // N(0, Sigma) x N(tau_0, s^2 I)
//   belief.observe_miss(map, C, lambda, c, p_d);         // a tilted point that did not fire
//
// Detection model (collimator.hpp, small angles). A beam whose ground crossing is believed at g
// (W) and whose lean is lambda (W) truly crosses the reflector plane at g + e and the opening's
// plane, H above it, at g + e + H lambda. The tube's reflector is at p_i, its opening at
// p_i + H tau. The beam fires iff both crossings are within c of the tube's axis:
//
//   ||e - C|| <= c   and   ||e - (C - H (lambda - tau))|| <= c,     C = p_i - g,
//
// a lens: the whole disc when the tool leans with the tube (lambda = tau), two discs
// H |lambda - tau| apart otherwise, nothing once H |lambda - tau| > 2c (past the acceptance
// angle: a tool-down search is blind to a tube leaning by more than atan(2c / H) = 8.2 deg for
// c = 4.77 mm). With the error map G of belief_grid.hpp the same holds for G e.
//
// Negative information is belief_grid.hpp's, lens by lens: w(e, tau_k) <- w (1 - p_d) inside
// the lens of class k. The lean classes are cell centres tau_k = tau_0 + step (a, b),
// |a|, |b| <= (T - 1) / 2, with prior weights proportional to the Gaussian density there. The
// lean is per tube: the belief carried to the next fiducial keeps its position part and takes
// that tube's lean prior afresh (respread_lean). Nothing here allocates.

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/geometry.hpp"
#include "algorithms/search/belief_grid.hpp"
#include "algorithms/search/search_status.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace fidseek::search {

struct LeanPrior {
  // tau_0, W (tan): the plate's normal, or the tube's lean as surveyed (mission_config.hpp
  // TiltConfig::tube_leans).
  Vec2 mean = Vec2::Zero();
  // Per axis (tan): the artifact's drawing tolerance on the tubes' perpendicularity and the
  // floor's levelness, or the survey's accuracy (firmware [mission] tube_tilt_sigma_rad).
  double sigma = 0.07;
  double step = 0.0;            // class spacing (tan); 0: 6 sigma / (T - 1), +-3 sigma covered
  double tube_height = 0.0667;  // H (m), the collimator's drawing
};

template <std::size_t N, std::size_t T>
class TiltBelief {
 public:
  static constexpr std::size_t kSide = N;
  static constexpr std::size_t kTiltSide = T;
  static constexpr std::size_t kLayers = T * T;
  using Grid = BeliefGrid<N>;
  using DiscMap = typename Grid::DiscMap;
  static_assert(T % 2 == 1, "an odd lean side puts a class on the prior's mean");

  [[nodiscard]] SearchStatus reset(const Mat2& covariance, double heading,
                                   const BeliefGridParams& params, const LeanPrior& prior) {
    if (!valid(prior)) {
      return SearchStatus::kInvalidParameters;
    }
    Grid position;
    const SearchStatus status = position.reset(covariance, heading, params);
    if (status != SearchStatus::kOk) {
      return status;
    }
    take_prior(prior);
    spread(position);
    return SearchStatus::kOk;
  }

  // The belief over the next tube: the position part kept (its error carries on), the lean
  // prior taken afresh (each tube leans on its own; a surveyed tube has its own mean). A
  // refused prior leaves the belief as it was.
  [[nodiscard]] SearchStatus respread_lean(const LeanPrior& prior) {
    if (!valid(prior)) {
      return SearchStatus::kInvalidParameters;
    }
    take_prior(prior);
    Grid position = layers_[0];
    for (std::size_t k = 1; k < kLayers; ++k) {
      position.accumulate(layers_[k]);
    }
    const double total = position.total();
    if (total > 0.0) {
      position.scale_by(1.0 / total);
    }
    spread(position);
    return SearchStatus::kOk;
  }

  // tau_k (W, tan).
  [[nodiscard]] Vec2 lean(std::size_t k) const {
    const double half = 0.5 * static_cast<double>(T - 1);
    const std::size_t row = k / T;  // the lean lattice is T x T, row-major
    const std::size_t column = k % T;
    return prior_.mean +
           step_ * Vec2(static_cast<double>(row) - half, static_cast<double>(column) - half);
  }
  [[nodiscard]] DiscMap disc_map(const Mat2& map) const { return layers_[0].disc_map(map); }

  // P(a beam with ground-crossing centre C and lean lambda fires), unnormalised (the mass of
  // the hypotheses in its lenses): C = G e_c in the disc map's terms.
  [[nodiscard]] double detection_mass(const DiscMap& map, const Vec2& centre, const Vec2& lean,
                                      double radius) const {
    double mass = 0.0;
    for_layers_in_view(lean, radius, [&](std::size_t k, const Vec2& shift) {
      mass += layers_[k].lens_mass(map, centre, centre - shift, radius);
    });
    return mass;
  }
  // detection_mass for every lean of `leans` at once, into masses[0 .. leans.size()): the
  // planner's hot loop. The disc's cells are found and mapped once (into `cells`), and each
  // lens then tests only its second disc; the sums run in detection_mass's order.
  struct MappedCell {
    std::size_t index = 0;  // the cell
    Vec2 mapped;            // G e of its centre
  };
  using DiscCells = FixedVector<MappedCell, N * N>;
  template <std::size_t L>
  void detection_masses(const DiscMap& map, const Vec2& centre, const FixedVector<Vec2, L>& leans,
                        double radius, DiscCells& cells, double* masses) const {
    cells.clear();
    layers_[0].for_disc_points(map, centre, radius, [&](std::size_t k, const Vec2& e) {
      static_cast<void>(cells.push_back(MappedCell{k, e}));
    });
    std::fill(masses, masses + leans.size(), 0.0);
    const double r2 = radius * radius;
    // Class by class (each layer's weights read together); every masses[j] still sums its
    // lenses in class order, as detection_mass does.
    for (std::size_t k = 0; k < kLayers; ++k) {
      const Grid& layer = layers_[k];
      const Vec2 tau = lean(k);
      for (std::size_t j = 0; j < leans.size(); ++j) {
        const Vec2 shift = lens_shift(leans[j], tau);
        if (!in_view(shift, radius)) {
          continue;
        }
        const Vec2 second = centre - shift;
        if (!second.allFinite()) {
          continue;  // as for_lens
        }
        double lens = 0.0;
        for (const MappedCell& cell : cells) {
          if ((cell.mapped - second).squaredNorm() <= r2) {
            lens += layer.weight(cell.index);
          }
        }
        masses[j] += lens;
      }
    }
  }
  // Negative information without renormalising; returns the lenses' mass before.
  double observe_miss_unnormalised(const DiscMap& map, const Vec2& centre, const Vec2& lean,
                                   double radius, double detection_probability) {
    double before = 0.0;
    for_layers_in_view(lean, radius, [&](std::size_t k, const Vec2& shift) {
      before += layers_[k].observe_miss_lens_unnormalised(map, centre, centre - shift, radius,
                                                          detection_probability, &marginal_);
    });
    return before;
  }
  // An upper bound on detection_mass(map, centre, lambda, radius) for every lean: the mass of
  // the disc summed over the layers (each lens lies in its layer's disc).
  [[nodiscard]] double any_lean_mass_bound(const DiscMap& map, const Vec2& centre,
                                           double radius) const {
    return marginal_.disc_mass(map, centre, radius);
  }
  double observe_miss(const DiscMap& map, const Vec2& centre, const Vec2& lean, double radius,
                      double detection_probability) {
    const double before =
        observe_miss_unnormalised(map, centre, lean, radius, detection_probability);
    const double remaining = 1.0 - detection_probability * before;
    if (remaining > 0.0) {
      for (Grid& layer : layers_) {
        layer.scale_by(1.0 / remaining);
      }
      marginal_.scale_by(1.0 / remaining);
    }
    return before;
  }

  [[nodiscard]] double total() const {
    double sum = 0.0;
    for (const Grid& layer : layers_) {
      sum += layer.total();
    }
    return sum;
  }
  [[nodiscard]] const Grid& layer(std::size_t k) const { return layers_[k]; }
  [[nodiscard]] double layer_mass(std::size_t k) const { return layers_[k].total(); }
  // The position error's moments over every lean, and the mean lean (W), for reports.
  [[nodiscard]] BeliefMoments error_moments() const {
    WeightSums sums;
    for (const Grid& layer : layers_) {
      layer.accumulate_sums(sums);
    }
    return moments_of(sums);
  }
  [[nodiscard]] Vec2 mean_lean() const {
    Vec2 m = Vec2::Zero();
    for (std::size_t k = 0; k < kLayers; ++k) {
      m += layers_[k].total() * lean(k);
    }
    const double t = total();
    return t > 0.0 ? Vec2(m / t) : prior_.mean;
  }
  [[nodiscard]] const LeanPrior& prior() const { return prior_; }
  [[nodiscard]] double lean_step() const { return step_; }
  [[nodiscard]] double heading() const { return layers_[0].heading(); }
  [[nodiscard]] bool contains(const Vec2& e) const { return layers_[0].contains(e); }
  [[nodiscard]] double half_extent_u() const { return layers_[0].half_extent_u(); }
  [[nodiscard]] double half_extent_w() const { return layers_[0].half_extent_w(); }

 private:
  [[nodiscard]] static bool valid(const LeanPrior& prior) {
    return prior.mean.allFinite() && prior.sigma > 0.0 && std::isfinite(prior.sigma) &&
           prior.step >= 0.0 && std::isfinite(prior.step) && prior.tube_height > 0.0 &&
           std::isfinite(prior.tube_height);
  }
  void take_prior(const LeanPrior& prior) {
    prior_ = prior;
    step_ =
        prior.step > 0.0 ? prior.step : 6.0 * prior.sigma / static_cast<double>(T > 1 ? T - 1 : 1);
  }
  void spread(const Grid& position) {
    std::array<double, kLayers> share{};
    double sum = 0.0;
    for (std::size_t k = 0; k < kLayers; ++k) {
      const Vec2 d = lean(k) - prior_.mean;
      share[k] = std::exp(-0.5 * d.squaredNorm() / (prior_.sigma * prior_.sigma));
      sum += share[k];
    }
    for (std::size_t k = 0; k < kLayers; ++k) {
      layers_[k] = position;
      layers_[k].scale_by(share[k] / sum);
    }
    marginal_ = position;
  }
  // f(k, H (lambda - tau_k)) for the classes a beam of lean lambda can see at all.
  template <typename F>
  void for_layers_in_view(const Vec2& lean_w, double radius, F&& f) const {
    for (std::size_t k = 0; k < kLayers; ++k) {
      const Vec2 shift = lens_shift(lean_w, lean(k));
      if (in_view(shift, radius)) {
        f(k, shift);
      }
    }
  }
  // H (lambda - tau): how far the opening's disc sits from the reflector's for the beam.
  [[nodiscard]] Vec2 lens_shift(const Vec2& lean_w, const Vec2& tau) const {
    return prior_.tube_height * (lean_w - tau);
  }
  // The two discs overlap: the beam is inside the tube's acceptance angle.
  [[nodiscard]] static bool in_view(const Vec2& shift, double radius) {
    return shift.squaredNorm() <= 4.0 * radius * radius;
  }

  std::array<Grid, kLayers> layers_{};
  Grid marginal_;  // the sum of the layers: the position belief whatever the lean
  LeanPrior prior_;
  double step_ = 0.0;
};

}  // namespace fidseek::search
