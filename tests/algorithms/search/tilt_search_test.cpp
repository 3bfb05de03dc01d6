// The `bayesian-6dof` belief and plan (issue 12) against hand-computed cases: the lean prior's
// shares, the lens of a tilted beam over a tilted tube (closed forms and an independent
// quadrature), negative information in all four dimensions, the plan reducing to the tested
// `bayesian` plan when the lean is known, and no heap while planning.

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/search/bayesian_search.hpp"
#include "algorithms/search/bayesian_tilt_search.hpp"
#include "algorithms/search/constant_speed_motion.hpp"
#include "algorithms/search/tilt_belief.hpp"
#include "tests/support/allocation_counter.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <memory>

using fidseek::Mat2;
using fidseek::ToolAim;
using fidseek::Vec2;
using fidseek::search::BayesianPlan;
using fidseek::search::BayesianSearchParams;
using fidseek::search::BayesianSearchRequest;
using fidseek::search::BayesianTiltPlan;
using fidseek::search::BayesianTiltSearchParams;
using fidseek::search::BayesianTiltSearchRequest;
using fidseek::search::BeliefGrid;
using fidseek::search::BeliefGridParams;
using fidseek::search::ConstantSpeedMotion;
using fidseek::search::ConstantSpeedParams;
using fidseek::search::LeanPrior;
using fidseek::search::SearchStatus;
using fidseek::search::TiltBelief;

namespace {

constexpr double kHeight = 0.0667;  // H (m)
constexpr double kRadius = 0.005;   // c (m)
constexpr double kSigma = 0.01;     // position sigma per axis (m)

// sigma 10 mm, no tail, 64 cells of 1 mm (6 sigma / 64 = 0.94 mm is finer): +-32 mm.
BeliefGridParams no_tail() {
  BeliefGridParams p;
  p.tail_weight = 0.0;
  return p;
}

// 3 x 3 lean classes 0.2 apart (H 0.2 = 13.3 mm > 2c: a beam sees one class, or two halfway).
using Small = TiltBelief<64, 3>;
std::unique_ptr<Small> small_belief() {
  auto belief = std::make_unique<Small>();
  LeanPrior prior;
  prior.sigma = 0.2;
  prior.step = 0.2;
  prior.tube_height = kHeight;
  REQUIRE(belief->reset(kSigma * kSigma * Mat2::Identity(), 0.0, no_tail(), prior) ==
          SearchStatus::kOk);
  return belief;
}

// The N(0, sigma^2 I) mass of {||e|| <= c, ||e - b|| <= c} by a 0.02 mm midpoint rule, over the
// box the first disc spans, normalised over the +-32 mm square the grid holds.
double gaussian_lens_mass(const Vec2& b, double c) {
  constexpr double h = 2e-5;
  double sum = 0.0;
  for (double x = -c + 0.5 * h; x < c; x += h) {
    for (double y = -c + 0.5 * h; y < c; y += h) {
      const Vec2 e(x, y);
      if (e.squaredNorm() <= c * c && (e - b).squaredNorm() <= c * c) {
        sum += std::exp(-0.5 * e.squaredNorm() / (kSigma * kSigma));
      }
    }
  }
  const double density = sum * h * h / (2.0 * 3.14159265358979323846 * kSigma * kSigma);
  const double box = std::erf(0.032 / (kSigma * std::sqrt(2.0)));
  return density / (box * box);
}

}  // namespace

SCENARIO("the lean prior's shares are the Gaussian's at the class centres") {
  const auto belief = small_belief();
  // sigma = step: centre e^0, edges e^-1/2, corners e^-1, normalised.
  const double z = 1.0 + 4.0 * std::exp(-0.5) + 4.0 * std::exp(-1.0);
  CHECK(belief->total() == Approx(1.0));
  CHECK(belief->layer_mass(4) == Approx(1.0 / z));
  CHECK(belief->layer_mass(1) == Approx(std::exp(-0.5) / z));
  CHECK(belief->layer_mass(0) == Approx(std::exp(-1.0) / z));
  // Class k: lean (k / 3 - 1, k % 3 - 1) 0.2.
  CHECK(belief->lean(7).x() == Approx(0.2));
  CHECK(belief->lean(7).y() == Approx(0.0).margin(1e-15));
  CHECK(belief->mean_lean().norm() < 1e-12);
}

SCENARIO("a beam sees the disc of the class it leans with, a lens between two, nothing beyond") {
  const auto belief = small_belief();
  const auto map = belief->disc_map(Mat2::Identity());
  const double z = 1.0 + 4.0 * std::exp(-0.5) + 4.0 * std::exp(-1.0);
  // The continuous disc: 1 - exp(-c^2 / (2 sigma^2)), over the grid's square.
  const double box = std::erf(0.032 / (kSigma * std::sqrt(2.0)));
  const double disc = (1.0 - std::exp(-0.125)) / (box * box);
  GIVEN("a tool-down beam at e = 0") {
    THEN("only the upright class is in view, its whole disc") {
      CHECK(belief->detection_mass(map, Vec2::Zero(), Vec2::Zero(), kRadius) ==
            Approx(disc / z).epsilon(0.03));
    }
  }
  GIVEN("a beam leaning 0.2 along x, with the class of tubes leaning so") {
    THEN("that class's whole disc") {
      CHECK(belief->detection_mass(map, Vec2::Zero(), Vec2(0.2, 0.0), kRadius) ==
            Approx(std::exp(-0.5) / z * disc).epsilon(0.03));
    }
  }
  GIVEN("a beam leaning 0.1, halfway between the upright and the leaning class") {
    // Each is H 0.1 = 6.67 mm off: a lens of two discs of 5 mm that far apart, one toward -x,
    // one toward +x; the same Gaussian mass by symmetry.
    const double lens = gaussian_lens_mass(Vec2(kHeight * 0.1, 0.0), kRadius);
    THEN("the two lenses, and no more") {
      CHECK(belief->detection_mass(map, Vec2::Zero(), Vec2(0.1, 0.0), kRadius) ==
            Approx((1.0 + std::exp(-0.5)) / z * lens).epsilon(0.06));
      // The lens is 17.2 mm^2 of the disc's 78.5 mm^2: the lens formula
      // 2 c^2 acos(d / 2c) - (d / 2) sqrt(4 c^2 - d^2).
      const double d = kHeight * 0.1;
      const double area = 2.0 * kRadius * kRadius * std::acos(d / (2.0 * kRadius)) -
                          0.5 * d * std::sqrt(4.0 * kRadius * kRadius - d * d);
      CHECK(area == Approx(17.2e-6).epsilon(0.01));
      CHECK(lens < 0.3 * disc);
    }
  }
  GIVEN("a beam leaning 0.35, past every class's acceptance") {
    THEN("it sees nothing") {
      CHECK(belief->detection_mass(map, Vec2::Zero(), Vec2(0.35, 0.0), kRadius) == 0.0);
    }
  }
}

SCENARIO("a miss removes its lenses' mass in every class it saw and leaves the rest") {
  auto belief = small_belief();
  const auto map = belief->disc_map(Mat2::Identity());
  const Vec2 lean(0.1, 0.0);
  const double before = belief->detection_mass(map, Vec2::Zero(), lean, kRadius);
  const double far_before = belief->layer_mass(0);  // a class the beam cannot see
  REQUIRE(before > 0.0);
  const double seen = belief->observe_miss(map, Vec2::Zero(), lean, kRadius, 1.0);
  CHECK(seen == Approx(before));
  CHECK(belief->total() == Approx(1.0));
  CHECK(belief->detection_mass(map, Vec2::Zero(), lean, kRadius) == Approx(0.0).margin(1e-15));
  // Unseen classes only renormalise: w / (1 - m).
  CHECK(belief->layer_mass(0) == Approx(far_before / (1.0 - before)));
  // The upright class's full disc kept what lay outside the lens.
  CHECK(belief->detection_mass(map, Vec2::Zero(), Vec2::Zero(), kRadius) > 0.0);
  WHEN("the lean is taken afresh for the next tube") {
    const auto position_before = [&] {
      double m = 0.0;
      for (std::size_t k = 0; k < Small::kLayers; ++k) {
        m += belief->layer(k).disc_mass(Vec2(0.003, 0.0), kRadius);
      }
      return m;
    }();
    // The next tube surveyed leaning (0.1, -0.05): its classes centre there.
    LeanPrior surveyed = belief->prior();
    surveyed.mean = Vec2(0.1, -0.05);
    REQUIRE(belief->respread_lean(surveyed) == SearchStatus::kOk);
    const double z = 1.0 + 4.0 * std::exp(-0.5) + 4.0 * std::exp(-1.0);
    THEN("the shares are the prior's about the tube's mean, the position marginal is kept") {
      CHECK(belief->layer_mass(4) == Approx(1.0 / z));
      CHECK(belief->layer_mass(0) == Approx(std::exp(-1.0) / z));
      CHECK(belief->lean(4).x() == Approx(0.1));
      CHECK(belief->lean(4).y() == Approx(-0.05));
      CHECK(belief->lean(0).x() == Approx(0.1 - 0.2));  // row -1, column -1, step 0.2
      CHECK(belief->lean(0).y() == Approx(-0.05 - 0.2));
      CHECK(belief->mean_lean().x() == Approx(0.1));
      double m = 0.0;
      for (std::size_t k = 0; k < Small::kLayers; ++k) {
        m += belief->layer(k).disc_mass(Vec2(0.003, 0.0), kRadius);
      }
      CHECK(m == Approx(position_before));
    }
    AND_WHEN("a prior that is not finite is offered") {
      LeanPrior bad = surveyed;
      bad.mean = Vec2(std::nan(""), 0.0);
      const double centre_before = belief->layer_mass(4);
      THEN("it is refused and the belief is as it was") {
        CHECK(belief->respread_lean(bad) == SearchStatus::kInvalidParameters);
        CHECK(belief->layer_mass(4) == centre_before);
        CHECK(belief->lean(4).x() == Approx(0.1));
      }
    }
  }
}

SCENARIO("the planner's lens sums over every lean equal the one-lean sums") {
  // The production lean side (7 x 7 classes), a belief thinned by misses at several leans, a
  // stretched and rotated error map, and the plan's 25 candidate leans.
  using Belief = TiltBelief<64, 7>;
  auto belief = std::make_unique<Belief>();
  LeanPrior prior;
  prior.sigma = 0.056;
  prior.tube_height = kHeight;
  Mat2 cov;
  cov << 4e-4, 5e-5, 5e-5, 6e-5;
  REQUIRE(belief->reset(cov, 0.3, BeliefGridParams{}, prior) == SearchStatus::kOk);
  Mat2 g;
  g << 1.3, 0.2, -0.1, 0.8;
  const auto map = belief->disc_map(g);
  fidseek::FixedVector<Vec2, 25> leans;
  for (int a = -2; a <= 2; ++a) {
    for (int b = -2; b <= 2; ++b) {
      static_cast<void>(leans.push_back(0.086 * Vec2(a, b)));
    }
  }
  auto cells = std::make_unique<Belief::DiscCells>();
  std::array<double, 25> fresh{};
  belief->detection_masses(map, Vec2::Zero(), leans, kRadius, *cells, fresh.data());
  const Vec2 miss_leans[] = {Vec2(0.0, 0.0), Vec2(0.086, 0.0), Vec2(-0.05, 0.09)};
  for (int row = 0; row < 3; ++row) {  // a 3 x 3 patch of misses, each column at its own lean
    for (int column = 0; column < 3; ++column) {
      static_cast<void>(belief->observe_miss(map, Vec2(0.004 * (column - 1), 0.003 * row),
                                             miss_leans[column], kRadius, 0.95));
    }
  }
  std::array<double, 25> masses{};
  const Vec2 centres[] = {Vec2::Zero(), Vec2(0.003, -0.002), Vec2(-0.02, 0.01), Vec2(0.011, 0.004)};
  for (const Vec2& centre : centres) {
    belief->detection_masses(map, centre, leans, kRadius, *cells, masses.data());
    for (std::size_t j = 0; j < leans.size(); ++j) {
      CAPTURE(centre.x(), centre.y(), j);
      CHECK(masses[j] == Approx(belief->detection_mass(map, centre, leans[j], kRadius))
                             .epsilon(1e-12)
                             .margin(1e-18));
    }
  }
  // The misses thinned what a tool-down beam at the centre sees, so the sums compared above
  // are of a belief no longer the prior.
  belief->detection_masses(map, Vec2::Zero(), leans, kRadius, *cells, masses.data());
  CHECK(masses[12] < 0.5 * fresh[12]);
}

namespace {

// The bayesian plan and the 6DOF plan with the lean known: one lean class, no lean candidate
// but it, so every lens is its disc and every move is the bayesian plan's. The same prior
// (covariance `cov`), request and tool model for both.
struct LeanKnownPlans {
  std::unique_ptr<BayesianPlan<64, 32>> flat = std::make_unique<BayesianPlan<64, 32>>();
  std::unique_ptr<BayesianTiltPlan<64, 1, 32>> tilted =
      std::make_unique<BayesianTiltPlan<64, 1, 32>>();
};
LeanKnownPlans plan_lean_known(const Mat2& cov, const BayesianSearchParams& params) {
  BeliefGrid<64> grid;
  REQUIRE(grid.reset(cov, 0.0, BeliefGridParams{}) == SearchStatus::kOk);
  auto tilt = std::make_unique<TiltBelief<64, 1>>();
  LeanPrior prior;
  prior.sigma = 0.05;
  REQUIRE(tilt->reset(cov, 0.0, BeliefGridParams{}, prior) == SearchStatus::kOk);
  BayesianSearchRequest request;
  request.base_mean = Vec2(0.5, 0.0);
  request.fiducial = Vec2(0.5, 0.34);
  request.tool_ground = request.fiducial - request.base_mean;
  request.base_velocity = Vec2(0.02, 0.0);
  ConstantSpeedParams motion;
  motion.start = Vec2(0.0, 0.34);
  motion.speed = 0.25;
  motion.settle_time = 0.05;
  motion.reach_radius = 10.0;
  LeanKnownPlans plans;
  ConstantSpeedMotion flat_model(motion);
  REQUIRE(fidseek::search::plan_bayesian_search(request, params, grid, flat_model, *plans.flat) ==
          SearchStatus::kOk);
  BayesianTiltSearchRequest tilted_request;
  tilted_request.position = request;
  BayesianTiltSearchParams tilted_params;
  tilted_params.position = params;
  tilted_params.lean_rings = 0;
  ConstantSpeedMotion tilted_model(motion);
  REQUIRE(fidseek::search::plan_bayesian_tilt_search(tilted_request, tilted_params, *tilt,
                                                     tilted_model,
                                                     *plans.tilted) == SearchStatus::kOk);
  REQUIRE(plans.tilted->search_points.size() == plans.flat->search_points.size());
  return plans;
}

}  // namespace

SCENARIO("with the lean known the 6DOF plan is the bayesian plan") {
  // Points one at a time: the points must be the tested plan's, one for one.
  BayesianSearchParams params;
  params.row_sweeps = false;
  const LeanKnownPlans plans = plan_lean_known(Vec2(4e-4, 1e-4).asDiagonal(), params);
  const auto& flat = plans.flat;
  const auto& tilted = plans.tilted;
  for (std::size_t k = 0; k < flat->search_points.size(); ++k) {
    CHECK((tilted->search_points[k].ground - flat->search_points[k]).norm() < 1e-12);
    CHECK(tilted->search_points[k].lean.norm() == 0.0);
    CHECK(tilted->point_probability[k] == Approx(flat->point_probability[k]));
    CHECK((tilted->retimed.points[k].ground - flat->retimed.points[k]).norm() < 1e-12);
  }
}

SCENARIO("with the lean known the 6DOF plan sweeps rows as the bayesian plan does") {
  // Row sweeps on in both, a correlated prior (no mirror ties). The first point is the aim's
  // own hypothesis in both (its disc for one settle beats every sweep), so the bayesian plan's
  // sweep from the aim's lattice place and the 6DOF plan's none at the first point agree;
  // every later point sweeps along the previous point's row.
  Mat2 cov;
  cov << 4e-4, 6e-5, 6e-5, 1e-4;
  BayesianSearchParams params;
  params.max_points = 16;
  REQUIRE(params.row_sweeps);
  const LeanKnownPlans plans = plan_lean_known(cov, params);
  const auto& flat = plans.flat;
  const auto& tilted = plans.tilted;
  int sweeps = 0;  // consecutive points more than one lattice pitch apart along a row
  const double q = std::sqrt(3.0) * params.detection_radius;
  for (std::size_t k = 0; k < flat->search_points.size(); ++k) {
    CHECK((tilted->search_points[k].ground - flat->search_points[k]).norm() < 1e-12);
    CHECK(tilted->point_probability[k] == Approx(flat->point_probability[k]));
    if (k > 0) {
      const Vec2 step = flat->point_errors[k] - flat->point_errors[k - 1];
      sweeps += std::abs(step.y()) < 1e-9 && std::abs(step.x()) > 1.5 * q ? 1 : 0;
    }
  }
  CHECK(sweeps > 0);  // the case tests sweeps, not only points one at a time
}

SCENARIO("the 6DOF plan leans once the upright hypotheses are searched, and never repeats") {
  auto belief = std::make_unique<TiltBelief<64, 11>>();
  LeanPrior prior;
  prior.sigma = 0.07;                          // 4 deg per axis: a third of the tubes beyond 5 deg
  const Mat2 cov = 2.5e-5 * Mat2::Identity();  // 5 mm per axis: a second fiducial's belief
  REQUIRE(belief->reset(cov, 0.0, BeliefGridParams{}, prior) == SearchStatus::kOk);
  BayesianTiltSearchRequest request;
  request.position.base_mean = Vec2(0.5, 0.0);
  request.position.fiducial = Vec2(0.5, 0.34);
  request.position.tool_ground = request.position.fiducial - request.position.base_mean;
  BayesianTiltSearchParams params;
  params.position.detection_probability = 1.0;
  params.position.max_points = 32;
  ConstantSpeedParams motion;
  motion.start = Vec2(0.0, 0.34);
  motion.reach_radius = 10.0;
  ConstantSpeedMotion model(motion);
  auto plan = std::make_unique<BayesianTiltPlan<64, 11, 32>>();
  std::size_t allocations = 0;
  SearchStatus status = SearchStatus::kOk;
  allocations = fidseek::test::count_allocations([&] {
    status = fidseek::search::plan_bayesian_tilt_search(request, params, *belief, model, *plan);
  });
  REQUIRE(status == SearchStatus::kOk);
  CHECK(allocations == 0);
  REQUIRE(plan->search_points.size() == 32);
  THEN("the first point is the present aim, tool down") {
    CHECK(plan->point_errors[0].norm() < 1e-12);
    CHECK(plan->point_leans[0].norm() < 1e-12);
  }
  THEN("later points lean, and no point is tried twice (p_d = 1 empties a tried lens)") {
    std::size_t leaning = 0;
    for (std::size_t k = 0; k < plan->search_points.size(); ++k) {
      leaning += plan->point_leans[k].norm() > 1e-9 ? 1 : 0;
      for (std::size_t j = 0; j < k; ++j) {
        const bool same = (plan->point_errors[k] - plan->point_errors[j]).norm() < 1e-12 &&
                          (plan->point_leans[k] - plan->point_leans[j]).norm() < 1e-12;
        CHECK_FALSE(same);
      }
      CHECK(plan->point_probability[k] > 0.0);
      CHECK(plan->point_probability[k] <= 1.0);
    }
    CHECK(leaning > 0);
  }
}

SCENARIO("the position error's covariance counts every lean class with its own misses") {
  GIVEN(
      "sigma 10 mm isotropic over +-5 sigma, 3 x 3 lean classes 0.4 apart, and a miss with "
      "p_d = 0.9 over a 10 mm disc at the centre, the beam leaning with the middle class") {
    auto belief = std::make_unique<TiltBelief<128, 3>>();
    BeliefGridParams params = no_tail();
    params.extent_sigmas = 5.0;
    params.min_cell = 1e-4;  // 0.78 mm cells, not the 1 mm default
    LeanPrior prior;
    prior.sigma = 0.4;
    prior.step = 0.4;
    prior.tube_height = kHeight;
    REQUIRE(belief->reset(kSigma * kSigma * Mat2::Identity(), 0.0, params, prior) ==
            SearchStatus::kOk);
    const double untouched = belief->error_moments().covariance(0, 0);
    static_cast<void>(belief->observe_miss(belief->disc_map(Mat2::Identity()), Vec2::Zero(),
                                           Vec2::Zero(), 0.01, 0.9));
    THEN("before it, sigma^2 in every class; after it, only the middle class has the hole") {
      // +-5 sigma leaves 1.5e-5 of the variance out.
      CHECK(untouched == Approx(kSigma * kSigma).epsilon(1e-3));
      // The other classes' lenses are H 0.4 = 26.7 mm apart, more than 2c = 20 mm: empty. The
      // middle class holds w = 1 / (1 + 2 e^-0.5)^2 = 0.20418 of the prior. In it, r^2 / sigma^2
      // is chi-square(2): P(r <= c) = 1 - e^-a, E[r^2; r <= c] = 2 sigma^2 (1 - e^-a (1 + a)),
      // a = c^2 / (2 sigma^2) = 0.5. Per axis, over what is left:
      // sigma^2 (1 - w p (1 - e^-a (1 + a))) / (1 - w p (1 - e^-a)) = 1.0601e-4.
      const double w = 1.0 / std::pow(1.0 + 2.0 * std::exp(-0.5), 2);
      const double a = 0.5;
      const double p = 0.9;
      const double expected = kSigma * kSigma * (1.0 - w * p * (1.0 - std::exp(-a) * (1.0 + a))) /
                              (1.0 - w * p * (1.0 - std::exp(-a)));
      const Mat2 got = belief->error_moments().covariance;
      CHECK(got(0, 0) == Approx(expected).epsilon(2e-3));
      CHECK(got(1, 1) == Approx(expected).epsilon(2e-3));
      CHECK(std::abs(got(0, 1)) < 1e-9);
      CHECK(belief->error_moments().mean.norm() < 1e-9);
    }
  }
}
