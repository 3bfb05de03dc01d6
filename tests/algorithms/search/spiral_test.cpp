// The spiral against eq. 1 read as r = a phi, a = pitch / (2 pi) (DESIGN.md).

#include "algorithms/search/spiral.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using fidseek::FixedVector;
using fidseek::Vec2;
using fidseek::search::SearchStatus;
using fidseek::search::SpiralParams;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

SCENARIO("the default spiral follows eq. 1 out to R = 4 cm") {
  GIVEN("pitch 12 mm, dphi = pi/5, R = 40 mm, centred at (0.30, -0.05)") {
    const SpiralParams params;
    const Vec2 centre(0.30, -0.05);
    FixedVector<Vec2, 64> points;
    REQUIRE(fidseek::search::spiral_points(centre, params, points) == SearchStatus::kOk);
    const double a = 0.012 / (2.0 * kPi);
    THEN("it has 34 points: R / (a dphi) = 0.04 * 10 / 0.012 = 33.3, so k = 0..33") {
      CHECK(points.size() == 34);
    }
    THEN("the first point is the centre") {
      CHECK(points[0].x() == centre.x());
      CHECK(points[0].y() == centre.y());
    }
    THEN("point k is at radius a k dphi and angle k dphi") {
      for (std::size_t k = 1; k < points.size(); ++k) {
        const double phi = static_cast<double>(k) * kPi / 5.0;
        const Vec2 d = points[k] - centre;
        CHECK(d.norm() == Approx(a * phi));
        CHECK(d.x() / d.norm() == Approx(std::cos(phi)).margin(1e-12));
        CHECK(d.y() / d.norm() == Approx(std::sin(phi)).margin(1e-12));
      }
    }
    THEN("consecutive turns are one pitch apart along a ray (10 steps = 2 pi)") {
      for (std::size_t k = 1; k + 10 < points.size(); ++k) {
        const Vec2 inner = points[k] - centre;
        const Vec2 outer = points[k + 10] - centre;
        CHECK((outer - inner).norm() == Approx(0.012));
        CHECK(outer.norm() - inner.norm() == Approx(0.012));
      }
    }
    THEN("the last point is within R and the next one would not be") {
      CHECK((points.back() - centre).norm() <= 0.04);
      CHECK(a * 34.0 * kPi / 5.0 > 0.04);
    }
  }
}

SCENARIO("a spiral whose outer radius is a whole number of steps keeps its last point") {
  // R = 2 turns of 10 mm with dphi = pi/2: a dphi = 2.5 mm, R / (a dphi) = 8 exactly.
  SpiralParams params;
  params.pitch = 0.010;
  params.angle_step = kPi / 2.0;
  params.outer_radius = 0.020;
  CHECK(fidseek::search::spiral_point_count(params) == 9);
}

SCENARIO("spiral overflow and bad parameters are reported") {
  GIVEN("a capacity of 10 for the 34-point default spiral") {
    FixedVector<Vec2, 10> points;
    CHECK(fidseek::search::spiral_points(Vec2::Zero(), SpiralParams(), points) ==
          SearchStatus::kCapacityExceeded);
    THEN("the output holds the first 10 points") {
      REQUIRE(points.size() == 10);
      CHECK(points[0].norm() == 0.0);
      CHECK(points[9].norm() == Approx(0.012 / (2.0 * kPi) * 9.0 * kPi / 5.0));
    }
  }
  GIVEN("non-positive or non-finite parameters") {
    FixedVector<Vec2, 64> points;
    SpiralParams zero_pitch;
    zero_pitch.pitch = 0.0;
    SpiralParams negative_step;
    negative_step.angle_step = -0.1;
    SpiralParams nan_radius;
    nan_radius.outer_radius = std::nan("");
    CHECK(fidseek::search::spiral_points(Vec2::Zero(), zero_pitch, points) ==
          SearchStatus::kInvalidParameters);
    CHECK(fidseek::search::spiral_points(Vec2::Zero(), negative_step, points) ==
          SearchStatus::kInvalidParameters);
    CHECK(fidseek::search::spiral_points(Vec2::Zero(), nan_radius, points) ==
          SearchStatus::kInvalidParameters);
    CHECK(fidseek::search::spiral_points(Vec2(std::nan(""), 0.0), SpiralParams(), points) ==
          SearchStatus::kNotFinite);
    CHECK(points.empty());
  }
}
