// The `bayesian` search's belief grid against hand-computed cases: the prior's shape and cell
// sizes, the scale-mixture tail, Bayes' rule for a miss, the ellipse mapping of disc_mass and
// the error-growth map G(tau). Every expected value is derived in the comment beside it.

#include "algorithms/search/belief_grid.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <memory>

using fidseek::Mat2;
using fidseek::Vec2;
using fidseek::search::BeliefGrid;
using fidseek::search::BeliefGridParams;
using fidseek::search::ErrorGrowth;
using fidseek::search::SearchStatus;

namespace {

BeliefGridParams plain_gaussian() {
  BeliefGridParams p;
  p.extent_sigmas = 3.0;
  p.min_cell = 0.001;
  p.tail_weight = 0.0;
  return p;
}

}  // namespace

SCENARIO("a plain Gaussian prior is normalised, symmetric, peaked at the centre") {
  GIVEN("sigma = 10 mm per axis, heading 0, 20 x 20 cells over +- 3 sigma") {
    BeliefGrid<20> belief;
    REQUIRE(belief.reset(1e-4 * Mat2::Identity(), 0.0, plain_gaussian()) == SearchStatus::kOk);
    THEN("the cells are 2 * 3 * 0.01 / 20 = 3 mm and the total is 1") {
      CHECK(belief.cell_u() == Approx(0.003));
      CHECK(belief.cell_w() == Approx(0.003));
      CHECK(belief.total() == Approx(1.0));
      CHECK(belief.half_extent_u() == Approx(0.03));
    }
    THEN("w(i, j) = w(N-1-i, j) = w(i, N-1-j) = w(j, i), the four centre cells the largest") {
      const double peak = belief.weight(9, 9);
      for (std::size_t i = 0; i < 20; ++i) {
        for (std::size_t j = 0; j < 20; ++j) {
          CHECK(belief.weight(i, j) == Approx(belief.weight(19 - i, j)));
          CHECK(belief.weight(i, j) == Approx(belief.weight(i, 19 - j)));
          CHECK(belief.weight(i, j) == Approx(belief.weight(j, i)));
          CHECK(belief.weight(i, j) <= peak);
        }
      }
      CHECK(belief.weight(10, 10) == Approx(peak));
      // Centre cells at (+-1.5 mm, +-1.5 mm); the next cell out at u = 4.5 mm: the density
      // ratio is exp(-(4.5^2 - 1.5^2) / (2 * 10^2)) = exp(-0.09).
      CHECK(belief.weight(11, 10) / peak == Approx(std::exp(-0.09)));
      CHECK(belief.mean().norm() < 1e-12);
      // Cell (9, 9) is at e = (-1.5 mm, -1.5 mm).
      CHECK(belief.cell_error(9, 9).x() == Approx(-0.0015));
      CHECK(belief.cell_error(9, 9).y() == Approx(-0.0015));
    }
  }
  GIVEN("sigma = 1 mm: 2 * 3 * 0.001 / 20 = 0.3 mm is below min_cell = 1 mm") {
    BeliefGrid<20> belief;
    REQUIRE(belief.reset(1e-6 * Mat2::Identity(), 0.0, plain_gaussian()) == SearchStatus::kOk);
    THEN("the cells are min_cell") {
      CHECK(belief.cell_u() == Approx(0.001));
      CHECK(belief.cell_w() == Approx(0.001));
      CHECK(belief.total() == Approx(1.0));
    }
  }
  GIVEN("sigma 20 mm along a track at heading 90 deg and 5 mm across it") {
    // Along the track is W's y: Sigma = diag(across^2, along^2) in W.
    BeliefGrid<20> belief;
    Mat2 cov;
    cov << 2.5e-5, 0.0, 0.0, 4e-4;
    REQUIRE(belief.reset(cov, 0.5 * 3.14159265358979323846, plain_gaussian()) == SearchStatus::kOk);
    THEN("cell_u = 6 * 0.02 / 20 = 6 mm, cell_w = max(1 mm, 6 * 0.005 / 20 = 1.5 mm)") {
      CHECK(belief.cell_u() == Approx(0.006));
      CHECK(belief.cell_w() == Approx(0.0015));
      // Cell (10, 10) is at track (3 mm, 0.75 mm): in W, R(90 deg) (u, w) = (-w, u).
      CHECK(belief.cell_error(10, 10).x() == Approx(-0.00075));
      CHECK(belief.cell_error(10, 10).y() == Approx(0.003));
    }
  }
}

SCENARIO("the scale-mixture tail weights a cell by the two Gaussians' densities") {
  // 21 cells: cell 10 is centred on e = 0 exactly, cell 10 + k at u = k * cell.
  // eps = 0.2, kappa = 2.5, sigma = 10 mm: the grid spans +- 3 kappa sigma = +- 75 mm, so the
  // cell is 0.15 / 21 = 7.142857 mm.
  // ratio(r) = ((1-eps) e^{-r^2/2s^2} + eps/k^2 e^{-r^2/2k^2s^2}) / ((1-eps) + eps/k^2).
  // k = 2: r = 14.2857 mm, r^2/s^2 = 100/49 = 2.040816,
  //   (0.8 e^{-1.020408} + 0.032 e^{-0.163265}) / 0.832
  //   = (0.8 * 0.360447 + 0.032 * 0.849366) / 0.832 = 0.379252.
  // k = 5: r = 35.714 mm, r^2/s^2 = 12.7551,
  //   (0.8 e^{-6.37755} + 0.032 e^{-1.020408}) / 0.832
  //   = (0.8 * 0.0016993 + 0.032 * 0.360447) / 0.832 = 0.015497
  //   (the tail carries 90 % of it: a plain Gaussian would give 0.0017).
  BeliefGridParams params;
  params.extent_sigmas = 3.0;
  params.min_cell = 0.001;
  params.tail_weight = 0.2;
  params.tail_scale = 2.5;
  BeliefGrid<21> belief;
  REQUIRE(belief.reset(1e-4 * Mat2::Identity(), 0.0, params) == SearchStatus::kOk);
  CHECK(belief.cell_u() == Approx(0.15 / 21.0));
  CHECK(belief.total() == Approx(1.0));
  const double centre = belief.weight(10, 10);
  CHECK(belief.weight(12, 10) / centre == Approx(0.379252).epsilon(1e-5));
  CHECK(belief.weight(10, 8) / centre == Approx(0.379252).epsilon(1e-5));
  CHECK(belief.weight(15, 10) / centre == Approx(0.015497).epsilon(1e-4));
  CHECK(belief.weight(10, 5) / centre == Approx(0.015497).epsilon(1e-4));
}

SCENARIO("a miss applies Bayes' rule to the disc it covered") {
  // sigma = 10 mm, 21 cells of 0.06 / 21 = 2.857 mm; cell 10 is on e = 0. A disc of radius 4 mm
  // about 0 holds the centre cell and its four edge neighbours (2.857 mm away); the diagonal
  // ones are 4.04 mm away, outside. With x = cell / sigma = 2/7 the grid's normaliser is
  // Z = (sum_{k=-10}^{10} e^{-k^2 x^2 / 2})^2 = 76.5677 and the disc's mass is
  // m = (1 + 4 e^{-x^2/2}) / Z = (1 + 4 * 0.960005) / 76.5677 = 0.0632123.
  BeliefGrid<21> prior;
  REQUIRE(prior.reset(1e-4 * Mat2::Identity(), 0.0, plain_gaussian()) == SearchStatus::kOk);
  const double m = 0.0632123;
  const auto in_disc = [](std::size_t i, std::size_t j) {
    return (i == 10 && j == 10) || (i == 10 && (j == 9 || j == 11)) ||
           (j == 10 && (i == 9 || i == 11));
  };
  REQUIRE(prior.disc_mass(Vec2::Zero(), 0.004) == Approx(m).epsilon(1e-5));
  WHEN("p_d = 1") {
    BeliefGrid<21> belief = prior;
    const double before = belief.observe_miss(Vec2::Zero(), 0.004, 1.0);
    THEN("the disc is emptied and every other cell scaled by 1 / (1 - m)") {
      CHECK(before == Approx(m).epsilon(1e-5));
      CHECK(belief.total() == Approx(1.0));
      CHECK(belief.disc_mass(Vec2::Zero(), 0.004) == 0.0);
      for (std::size_t i = 0; i < 21; ++i) {
        for (std::size_t j = 0; j < 21; ++j) {
          const double expected = in_disc(i, j) ? 0.0 : prior.weight(i, j) / (1.0 - m);
          CHECK(belief.weight(i, j) == Approx(expected).epsilon(1e-5));
        }
      }
    }
  }
  WHEN("p_d = 0.9") {
    BeliefGrid<21> belief = prior;
    const double before = belief.observe_miss(Vec2::Zero(), 0.004, 0.9);
    THEN("the disc keeps 0.1 of its share, all renormalised by 1 - 0.9 m") {
      // P(e | miss) = P(miss | e) P(e) / P(miss), P(miss | e in disc) = 0.1, P(miss | e out) =
      // 1, P(miss) = 1 - 0.9 m = 0.943109: the disc now holds 0.1 m / 0.943109 = 0.0067025.
      CHECK(before == Approx(m).epsilon(1e-5));
      CHECK(belief.total() == Approx(1.0));
      CHECK(belief.disc_mass(Vec2::Zero(), 0.004) == Approx(0.0067025).epsilon(1e-4));
      const double norm = 1.0 - 0.9 * m;
      for (std::size_t i = 0; i < 21; ++i) {
        for (std::size_t j = 0; j < 21; ++j) {
          const double keep = in_disc(i, j) ? 0.1 : 1.0;
          CHECK(belief.weight(i, j) == Approx(keep * prior.weight(i, j) / norm).epsilon(1e-5));
        }
      }
    }
  }
  WHEN("the unnormalised update is used") {
    BeliefGrid<21> belief = prior;
    Mat2 identity = Mat2::Identity();
    const double before = belief.observe_miss_unnormalised(identity, Vec2::Zero(), 0.004, 0.9);
    THEN("the total drops by p_d m") {
      CHECK(before == Approx(m).epsilon(1e-5));
      CHECK(belief.total() == Approx(1.0 - 0.9 * m).epsilon(1e-5));
    }
  }
}

SCENARIO("disc_mass through a map G counts the cells G carries into the disc") {
  // ||2 e - c|| <= r  <=>  ||e - c/2|| <= r/2: the same cells, so the same mass, on a grid at
  // an angle too (the mapping is in W, the grid in the track frame).
  BeliefGrid<40> belief;
  Mat2 cov;
  cov << 2.0e-4, 3.0e-5, 3.0e-5, 8.0e-5;
  REQUIRE(belief.reset(cov, 0.4, BeliefGridParams()) == SearchStatus::kOk);
  const Mat2 twice = 2.0 * Mat2::Identity();
  const Vec2 centre(0.0061, -0.0033);
  const double direct = belief.disc_mass(0.5 * centre, 0.5 * 0.0107);
  CHECK(direct > 0.01);
  CHECK(direct < 0.5);
  CHECK(belief.disc_mass(twice, centre, 0.0107) == Approx(direct));
  // And G = I is disc_mass itself.
  const Mat2 identity = Mat2::Identity();
  CHECK(belief.disc_mass(identity, centre, 0.0107) == Approx(belief.disc_mass(centre, 0.0107)));
}

SCENARIO("the error-growth map G(tau) = C(tau, tau_b) P(tau_b)^-1") {
  GIVEN("a general covariance of position and velocity error") {
    ErrorGrowth growth;
    growth.pp << 4e-4, 1e-5, 1e-5, 1e-4;
    growth.pv << 1e-5, 2e-6, 0.0, 3e-6;
    growth.vv << 1e-6, 0.0, 0.0, 2e-6;
    growth.belief_tau = 3.0;
    THEN("G(tau_b) = I") {
      const Mat2 g = growth.map(3.0);
      CHECK(g(0, 0) == Approx(1.0));
      CHECK(g(1, 1) == Approx(1.0));
      CHECK(std::abs(g(0, 1)) < 1e-12);
      CHECK(std::abs(g(1, 0)) < 1e-12);
    }
  }
  GIVEN("pure velocity error: pp = 0, pv = 0, vv = s^2 I, tau_b = 2 s") {
    // C(tau, 2) = 2 tau s^2 I, P(2) = 4 s^2 I: G(tau) = (tau / 2) I, the error e_v tau.
    ErrorGrowth growth;
    growth.vv = 1e-6 * Mat2::Identity();
    growth.belief_tau = 2.0;
    const Mat2 g = growth.map(5.0);
    CHECK(g(0, 0) == Approx(2.5));
    CHECK(g(1, 1) == Approx(2.5));
    CHECK(std::abs(g(0, 1)) < 1e-12);
    CHECK(growth.map(1.0)(0, 0) == Approx(0.5));
  }
  GIVEN("pure position error: vv = 0, pv = 0") {
    // C(tau, tau_b) = P_pp for every tau: G = I (the error does not move).
    ErrorGrowth growth;
    growth.pp << 4e-4, 1e-5, 1e-5, 1e-4;
    growth.belief_tau = 2.0;
    const Mat2 g = growth.map(7.0);
    CHECK(g(0, 0) == Approx(1.0));
    CHECK(g(1, 1) == Approx(1.0));
    CHECK(std::abs(g(0, 1)) < 1e-12);
    CHECK(std::abs(g(1, 0)) < 1e-12);
  }
  GIVEN("isotropic blocks a I, b I, c I") {
    // G(tau) = (a + (tau_b + tau) b + tau tau_b c) / (a + 2 tau_b b + tau_b^2 c) I; a = 1e-4,
    // b = 1e-5, c = 1e-6, tau_b = 1, tau = 4: (1e-4 + 5e-5 + 4e-6) / (1e-4 + 2e-5 + 1e-6)
    // = 1.54e-4 / 1.21e-4 = 1.272727.
    ErrorGrowth growth;
    growth.pp = 1e-4 * Mat2::Identity();
    growth.pv = 1e-5 * Mat2::Identity();
    growth.vv = 1e-6 * Mat2::Identity();
    growth.belief_tau = 1.0;
    CHECK(growth.map(4.0)(0, 0) == Approx(1.272727));
    CHECK(growth.map(4.0)(1, 1) == Approx(1.272727));
  }
  GIVEN("no error at all (P singular)") {
    THEN("G = I") { CHECK(ErrorGrowth().map(5.0) == Mat2::Identity()); }
  }
}

SCENARIO("a covariance that is not positive definite is refused") {
  BeliefGrid<20> belief;
  Mat2 indefinite;
  indefinite << 1e-4, 2e-4, 2e-4, 1e-4;  // det = 1e-8 - 4e-8 < 0
  CHECK(belief.reset(indefinite, 0.0, plain_gaussian()) == SearchStatus::kCovarianceNotPositive);
  CHECK(belief.reset(-1e-4 * Mat2::Identity(), 0.0, plain_gaussian()) ==
        SearchStatus::kCovarianceNotPositive);
  CHECK(belief.reset(Mat2::Zero(), 0.0, plain_gaussian()) == SearchStatus::kCovarianceNotPositive);
  Mat2 nan = 1e-4 * Mat2::Identity();
  nan(0, 0) = std::nan("");
  CHECK(belief.reset(nan, 0.0, plain_gaussian()) == SearchStatus::kInvalidParameters);
  BeliefGridParams bad_tail = plain_gaussian();
  bad_tail.tail_weight = 1.0;
  CHECK(belief.reset(1e-4 * Mat2::Identity(), 0.0, bad_tail) == SearchStatus::kInvalidParameters);
}

SCENARIO("a refused reset leaves the belief as it was") {
  GIVEN("a belief reset to sigma = 10 mm at heading 0.3 and updated by a miss") {
    BeliefGrid<20> belief;
    REQUIRE(belief.reset(1e-4 * Mat2::Identity(), 0.3, plain_gaussian()) == SearchStatus::kOk);
    belief.observe_miss(Vec2(0.002, -0.001), 0.004, 0.9);
    const BeliefGrid<20> before = belief;
    const auto unchanged = [&]() {
      CHECK(belief.heading() == before.heading());
      CHECK(belief.cell_u() == before.cell_u());
      CHECK(belief.cell_w() == before.cell_w());
      std::size_t differing = 0;
      for (std::size_t i = 0; i < BeliefGrid<20>::kSide; ++i) {
        for (std::size_t j = 0; j < BeliefGrid<20>::kSide; ++j) {
          differing += belief.weight(i, j) == before.weight(i, j) ? 0 : 1;
        }
      }
      CHECK(differing == 0);
    };
    WHEN("a reset at a new heading has a covariance that is not positive definite") {
      Mat2 indefinite;
      indefinite << 1e-4, 2e-4, 2e-4, 1e-4;  // det = 1e-8 - 4e-8 < 0
      CHECK(belief.reset(indefinite, 1.2, plain_gaussian()) ==
            SearchStatus::kCovarianceNotPositive);
      THEN("heading, cells and weights are the old ones") { unchanged(); }
    }
    WHEN("a reset at a new heading has a tail weight of 1 (no core left)") {
      BeliefGridParams bad_tail = plain_gaussian();
      bad_tail.tail_weight = 1.0;
      CHECK(belief.reset(4e-4 * Mat2::Identity(), 1.2, bad_tail) ==
            SearchStatus::kInvalidParameters);
      THEN("heading, cells and weights are the old ones") { unchanged(); }
    }
    WHEN("a reset has a NaN heading") {
      CHECK(belief.reset(4e-4 * Mat2::Identity(), std::nan(""), plain_gaussian()) ==
            SearchStatus::kInvalidParameters);
      THEN("heading, cells and weights are the old ones") { unchanged(); }
    }
    WHEN("a reset's cells are so large that the prior has no mass at any cell centre") {
      // min_cell = 1000 m: the nearest centres are 500 m = 5e4 sigma out per axis, so each
      // density is exp(-0.5 * 2 * 2.5e9) = 0 in double and the total is 0.
      BeliefGridParams huge_cells = plain_gaussian();
      huge_cells.min_cell = 1000.0;
      CHECK(belief.reset(1e-4 * Mat2::Identity(), 1.2, huge_cells) == SearchStatus::kNotFinite);
      THEN("heading, cells and weights are the old ones") { unchanged(); }
    }
  }
}

SCENARIO("the summed-area table bounds a disc's mass by its box of cells") {
  GIVEN("sigma 10 mm by 6 mm at 30 deg, 20 x 20 cells, two misses taken after the table") {
    BeliefGrid<20> belief;
    Mat2 cov;
    cov << 1e-4, 2e-5, 2e-5, 3.6e-5;
    REQUIRE(belief.reset(cov, 0.5236, plain_gaussian()) == SearchStatus::kOk);
    BeliefGrid<20>::AreaTable table{};
    belief.fill_area_table(table);
    THEN("a box's entry is the sum of its cells, the whole grid's the total") {
      BeliefGrid<20>::CellBox box;
      box.i0 = 3;
      box.i1 = 7;
      box.j0 = 10;
      box.j1 = 12;
      double by_hand = 0.0;
      for (std::size_t i = 3; i < 7; ++i) {
        by_hand += belief.weight(i, 10) + belief.weight(i, 11);
      }
      CHECK(BeliefGrid<20>::box_mass(table, box) == Approx(by_hand).epsilon(1e-12));
      box = {0, 20, 0, 20};
      CHECK(BeliefGrid<20>::box_mass(table, box) == Approx(belief.total()).epsilon(1e-12));
      box = {5, 5, 0, 20};
      CHECK(BeliefGrid<20>::box_mass(table, box) == 0.0);
    }
    static_cast<void>(belief.observe_miss(Vec2(0.003, 0.001), 0.005, 0.95));
    static_cast<void>(belief.observe_miss(Vec2(-0.004, 0.0), 0.005, 0.95));
    // Renormalised after the misses, the cells outside them grew: bound the unnormalised
    // weights, which only fell (the planner's scratch copy).
    BeliefGrid<20> fallen;
    REQUIRE(fallen.reset(cov, 0.5236, plain_gaussian()) == SearchStatus::kOk);
    static_cast<void>(
        fallen.observe_miss_unnormalised(Mat2::Identity(), Vec2(0.003, 0.001), 0.005, 0.95));
    THEN("through a stretching G the bound holds every disc and is its box, not the grid") {
      Mat2 g;
      g << 1.1, 0.05, -0.02, 0.95;
      const auto map = fallen.disc_map(g);
      const double sin_h = std::sin(0.5236);
      const double cos_h = std::cos(0.5236);
      int boxes_below_total = 0;
      for (double x = -0.03; x <= 0.03; x += 0.0025) {
        for (double y = -0.02; y <= 0.02; y += 0.0025) {
          const Vec2 e(x, y);  // a hypothesis, carried by G to G e
          const Vec2 track(cos_h * x + sin_h * y, cos_h * y - sin_h * x);
          const double bound = fallen.disc_mass_bound(table, map, track, 0.005);
          const double mass = fallen.disc_mass(map, g * e, 0.005);
          CHECK(bound >= mass - 1e-15);
          // The box's sum over the table's (pre-miss) weights.
          CHECK(bound == Approx(BeliefGrid<20>::box_mass(table, fallen.disc_box(map, g * e, 0.005)))
                             .margin(1e-15));
          boxes_below_total += bound < 0.5 ? 1 : 0;
        }
      }
      CHECK(boxes_below_total > 100);
    }
  }
}

SCENARIO("a belief's covariance is the moments of what it holds, not of its prior") {
  // One-dimensional Gaussian truncated at +-k sigma: variance sigma^2 (1 - 2 k phi(k) / erf(k /
  // sqrt 2)), phi the standard normal density.
  const auto truncated = [](double k) {
    const double phi = std::exp(-0.5 * k * k) / std::sqrt(2.0 * M_PI);
    return 1.0 - 2.0 * k * phi / std::erf(k / std::sqrt(2.0));
  };
  GIVEN("sigma 10 mm along and 5 mm across a track at 0.3 rad, +-3 sigma on 128 x 128 cells") {
    const double heading = 0.3;
    Mat2 r;
    r << std::cos(heading), -std::sin(heading), std::sin(heading), std::cos(heading);
    const Mat2 track = Vec2(1e-4, 2.5e-5).asDiagonal();
    auto belief = std::make_unique<BeliefGrid<128>>();
    BeliefGridParams params = plain_gaussian();
    params.min_cell = 1e-4;  // the 1 mm default would widen both axes past +-3 sigma
    REQUIRE(belief->reset(r * track * r.transpose(), heading, params) == SearchStatus::kOk);
    THEN("it is R diag(0.9733 sigma_u^2, 0.9733 sigma_w^2) R^T: the box cuts both axes") {
      // 1 - 6 phi(3) / erf(3 / sqrt 2) = 0.97333. The weights are the density at the cells'
      // centres (0.47 mm by 0.23 mm cells): the sums' error is far below 1e-3.
      const Mat2 expected = truncated(3.0) * r * track * r.transpose();
      const Mat2 got = belief->moments().covariance;
      CHECK(got(0, 0) == Approx(expected(0, 0)).epsilon(1e-3));
      CHECK(got(1, 1) == Approx(expected(1, 1)).epsilon(1e-3));
      CHECK(got(0, 1) == Approx(expected(0, 1)).epsilon(1e-3));
      CHECK(got(1, 0) == Approx(got(0, 1)));
    }
  }
  GIVEN("sigma 10 mm isotropic, +-5 sigma, a miss with p_d = 0.9 over a 10 mm disc at its centre") {
    auto belief = std::make_unique<BeliefGrid<128>>();
    BeliefGridParams params = plain_gaussian();
    params.extent_sigmas = 5.0;
    params.min_cell = 1e-4;  // 0.78 mm cells, not the 1 mm default
    REQUIRE(belief->reset(1e-4 * Mat2::Identity(), 0.0, params) == SearchStatus::kOk);
    static_cast<void>(belief->observe_miss(Vec2::Zero(), 0.01, 0.9));
    THEN("the hole widens it to sigma^2 (1 - p (1 - e^-a (1 + a))) / (1 - p (1 - e^-a))") {
      // r^2 / sigma^2 is chi-square with 2 degrees of freedom: P(r <= c) = 1 - e^-a and
      // E[r^2; r <= c] = 2 sigma^2 (1 - e^-a (1 + a)), a = c^2 / (2 sigma^2) = 0.5. Per axis
      // half of E[r^2] over what is left: 1.0e-4 * 0.91883 / 0.64587 = 1.4226e-4. The disc is
      // 12.8 cells across its radius; its cell-centre edge leaves ~0.5 % of its mass in doubt.
      const double a = 0.5;
      const double p = 0.9;
      const double expected =
          1e-4 * (1.0 - p * (1.0 - std::exp(-a) * (1.0 + a))) / (1.0 - p * (1.0 - std::exp(-a)));
      const Mat2 got = belief->moments().covariance;
      CHECK(got(0, 0) == Approx(expected).epsilon(5e-3));
      CHECK(got(1, 1) == Approx(expected).epsilon(5e-3));
      CHECK(std::abs(got(0, 1)) < 1e-9);
    }
    THEN("a belief with no mass left has no covariance rather than a NaN") {
      // A certain miss over a 1 m disc, the whole grid.
      static_cast<void>(belief->observe_miss_unnormalised(belief->disc_map(Mat2::Identity()),
                                                          Vec2::Zero(), 1.0, 1.0));
      REQUIRE(belief->total() == 0.0);
      CHECK(belief->moments().covariance == Mat2::Zero());
    }
  }
}
