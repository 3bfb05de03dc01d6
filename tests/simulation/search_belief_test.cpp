// What `fidseek-sim samples` prints of the bayesian belief, against closed forms: the grid's
// moments are those of a Gaussian truncated at the grid's edge, and a disc's mass is the
// Rayleigh integral over the truncated Gaussian.
#include <catch2/catch.hpp>
#include <cmath>

#include "simulation/experiment/search_belief.hpp"

namespace fidseek::sim {
namespace {

// A plain Gaussian (no tail component) on a grid fine enough for the midpoint rule: +-3 sigma.
search::BeliefGridParams plain() {
  search::BeliefGridParams p;
  p.tail_weight = 0.0;
  p.min_cell = 1e-6;
  return p;
}

// Var of N(0, 1) truncated to [-3, 3]: 1 - 2 * 3 phi(3) / (2 Phi(3) - 1), phi(3) =
// exp(-4.5) / sqrt(2 pi) = 0.0044318, 2 Phi(3) - 1 = erf(3 / sqrt 2) = 0.9973002.
constexpr double kTruncatedVariance = 1.0 - 6.0 * 0.0044318484 / 0.9973002039;  // 0.973337

SCENARIO("the belief grid's moments are the truncated Gaussian's") {
  GIVEN("a prior with 8 mm along and 3 mm across a track at heading 0.3 rad") {
    const double heading = 0.3;
    const double su = 0.008;
    const double sw = 0.003;
    Mat2 r;
    r << std::cos(heading), -std::sin(heading), std::sin(heading), std::cos(heading);
    const Mat2 track = (Mat2() << su * su, 0.0, 0.0, sw * sw).finished();
    const Mat2 sigma = r * track * r.transpose();
    search::BeliefGrid<80> grid;
    REQUIRE(grid.reset(sigma, heading, plain()) == search::SearchStatus::kOk);
    WHEN("its moments are taken") {
      const GridMoments m = grid_moments(grid);
      THEN("the mean is 0 and the covariance is 0.97334 Sigma (each axis cut at 3 sigma)") {
        CHECK(m.total == Approx(1.0).epsilon(1e-12));
        CHECK(m.mean.norm() < 1e-12);
        const Mat2 expected = kTruncatedVariance * sigma;
        for (int i = 0; i < 2; ++i) {
          for (int j = 0; j < 2; ++j) {
            CHECK(m.covariance(i, j) == Approx(expected(i, j)).epsilon(0.005).margin(1e-12));
          }
        }
      }
    }
  }
}

SCENARIO("a disc's belief mass is the Rayleigh integral over the truncated Gaussian") {
  GIVEN("an isotropic prior, sigma = 5 mm, on the grid") {
    const double s = 0.005;
    search::BeliefGrid<80> grid;
    REQUIRE(grid.reset(s * s * Mat2::Identity(), 0.0, plain()) == search::SearchStatus::kOk);
    THEN("the disc of radius 2 sigma about the mean holds (1 - e^-2) / erf(3 / sqrt 2)^2") {
      // P(|e| <= 2 s) = 1 - exp(-2) = 0.864665 for the untruncated Gaussian; the grid holds
      // only the square +-3 s, mass erf(3 / sqrt 2)^2 = 0.994608, and is normalised to it.
      const double expected = (1.0 - std::exp(-2.0)) / (0.9973002039 * 0.9973002039);
      CHECK(grid.disc_mass(Vec2::Zero(), 2.0 * s) == Approx(expected).epsilon(0.01));
    }
    THEN("a disc of radius sigma 2 sigma off the mean holds the Gaussian's mass there") {
      // Small disc far out: mass ~ density x area = exp(-2) / (2 pi s^2) x pi s^2 x (1 +
      // curvature terms); integrated exactly by a 2-D midpoint rule here (independent of the
      // grid's cells: 400 x 400 points over the disc's box).
      const Vec2 c(2.0 * s, 0.0);
      double mass = 0.0;
      const int k = 400;
      const double h = 2.0 * s / k;
      for (int a = 0; a < k; ++a) {
        for (int b = 0; b < k; ++b) {
          const double x = c.x() - s + (a + 0.5) * h;
          const double y = c.y() - s + (b + 0.5) * h;
          if ((Vec2(x, y) - c).norm() <= s) {
            mass += std::exp(-0.5 * (x * x + y * y) / (s * s)) / (2.0 * M_PI * s * s) * h * h;
          }
        }
      }
      mass /= 0.9973002039 * 0.9973002039;
      CHECK(grid.disc_mass(c, s) == Approx(mass).epsilon(0.02));
    }
  }
}

}  // namespace
}  // namespace fidseek::sim
