// The kDistanceDriven process noise against hand-computed blocks: per metre driven, position
// variances (q_along, q_across) and velocity variances |v|^2 (r_along, r_across), in the track
// frame rotated into W (constant_velocity_filter.hpp).

#include "algorithms/estimation/constant_velocity_filter.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using fidseek::Vec2;
using fidseek::estimation::ConstantVelocityFilter;
using fidseek::estimation::FilterParams;
using fidseek::estimation::FilterStatus;
using fidseek::estimation::Mat4;
using fidseek::estimation::ProcessNoiseModel;
using fidseek::estimation::StateIndex;
using fidseek::estimation::Vec4;

namespace {

// q = (4e-6, 1e-6) m^2/m, r = (2e-6, 3e-5) 1/m.
FilterParams distance_params() {
  FilterParams p;
  p.noise_model = ProcessNoiseModel::kDistanceDriven;
  p.per_metre.position = Vec2(4e-6, 1e-6);
  p.per_metre.velocity = Vec2(2e-6, 3e-5);
  return p;
}

ConstantVelocityFilter moving_at(const Vec2& v) {
  // Zero initial covariance: after predict(dt) the covariance is Q(dt) alone (A 0 A^T = 0).
  return ConstantVelocityFilter(Vec4(0.2, v.x(), -0.1, v.y()), Mat4::Zero(), distance_params());
}

constexpr int kX = StateIndex::kX;
constexpr int kVx = StateIndex::kVx;
constexpr int kY = StateIndex::kY;
constexpr int kVy = StateIndex::kVy;

// Q with position block P and velocity block V (W), zero elsewhere.
Mat4 blocks(double pxx, double pxy, double pyy, double vxx, double vxy, double vyy) {
  Mat4 q = Mat4::Zero();
  q(kX, kX) = pxx;
  q(kX, kY) = q(kY, kX) = pxy;
  q(kY, kY) = pyy;
  q(kVx, kVx) = vxx;
  q(kVx, kVy) = q(kVy, kVx) = vxy;
  q(kVy, kVy) = vyy;
  return q;
}

void check_equal(const Mat4& actual, const Mat4& expected) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      CHECK(actual(i, j) == Approx(expected(i, j)).margin(1e-18));
    }
  }
}

}  // namespace

SCENARIO("distance-driven noise grows with the metres driven, wider along the track") {
  GIVEN("a base at v = (0.03, 0) m/s predicted 2 s: d = 0.06 m") {
    ConstantVelocityFilter f = moving_at(Vec2(0.03, 0.0));
    // Position: 0.06 diag(4e-6, 1e-6) = diag(2.4e-7, 6e-8). Velocity: 0.06 * 0.03^2 = 5.4e-5
    // times diag(2e-6, 3e-5) = diag(1.08e-10, 1.62e-9).
    const Mat4 expected = blocks(2.4e-7, 0.0, 6e-8, 1.08e-10, 0.0, 1.62e-9);
    THEN("Q(2) is those blocks on the (x, y) and (xdot, ydot) slots") {
      check_equal(f.process_noise(2.0), expected);
    }
    THEN("predict(2) adds exactly Q(2) to a zero covariance") {
      REQUIRE(f.predict(2.0) == FilterStatus::kOk);
      check_equal(f.covariance(), expected);
    }
  }
  GIVEN("the same speed along +y") {
    ConstantVelocityFilter f = moving_at(Vec2(0.0, 0.03));
    THEN("the blocks rotate: along is y") {
      check_equal(f.process_noise(2.0), blocks(6e-8, 0.0, 2.4e-7, 1.62e-9, 0.0, 1.08e-10));
    }
  }
  GIVEN("the same speed at 45 degrees, v = 0.03 (1, 1) / sqrt 2") {
    const double h = 0.03 / std::sqrt(2.0);
    ConstantVelocityFilter f = moving_at(Vec2(h, h));
    THEN("R diag(a, b) R^T = [(a+b)/2 (a-b)/2; (a-b)/2 (a+b)/2]") {
      // Position: a = 2.4e-7, b = 6e-8: (1.5e-7, 9e-8). Velocity: a = 1.08e-10, b = 1.62e-9:
      // (8.64e-10, -7.56e-10).
      check_equal(f.process_noise(2.0),
                  blocks(1.5e-7, 9e-8, 1.5e-7, 8.64e-10, -7.56e-10, 8.64e-10));
    }
  }
  GIVEN("a base at rest") {
    ConstantVelocityFilter f = moving_at(Vec2::Zero());
    THEN("nothing is added however long it waits") {
      check_equal(f.process_noise(100.0), Mat4::Zero());
      REQUIRE(f.predict(100.0) == FilterStatus::kOk);
      check_equal(f.covariance(), Mat4::Zero());
    }
  }
}
