// The joint timing law against its closed form, and the synchronised trajectory q(t) against the
// limits it must respect, sampled at the simulator's 1 kHz.
//
// v = 1 rad/s and a = 4 rad/s^2 give the branch point v^2/a = 0.25 rad:
//   D = 0.5  rad (trapezoid): T = D/v + v/a = 0.5 + 0.25 = 0.75 s
//   D = 0.1  rad (triangle):  T = 2 sqrt(D/a) = 2 sqrt(0.025) = 0.316227766 s
//   D = 0.25 rad (both):      T = 0.25 + 0.25 = 2 sqrt(0.0625) = 0.5 s

#include <catch2/catch.hpp>
#include <cmath>

#include "algorithms/kinematics/joint_trapezoid.hpp"

using namespace fidseek::kinematics;

namespace {

const JointVector kSpeed = JointVector::Constant(1.0);
const JointVector kAccel = JointVector::Constant(4.0);

JointVector joints(double a, double b, double c, double d, double e, double f, double g) {
  JointVector q;
  q << a, b, c, d, e, f, g;
  return q;
}

}  // namespace

SCENARIO("one joint's rest-to-rest time follows the closed form on both branches") {
  CHECK(trapezoid_time(0.5, 1.0, 4.0) == Approx(0.75).margin(1e-12));
  CHECK(trapezoid_time(0.1, 1.0, 4.0) == Approx(0.316227766016838).margin(1e-12));
  CHECK(trapezoid_time(0.25, 1.0, 4.0) == Approx(0.5).margin(1e-12));
  CHECK(trapezoid_time(0.0, 1.0, 4.0) == 0.0);
  // A slower joint: v = 0.5, a = 2: v^2/a = 0.125; D = 1 gives 2 + 0.25 = 2.25 s.
  CHECK(trapezoid_time(1.0, 0.5, 2.0) == Approx(2.25).margin(1e-12));
}

SCENARIO("a synchronised move lasts as long as its slowest joint") {
  GIVEN("equal limits and one joint moving farther than the rest") {
    const JointVector from = joints(0.1, 0.2, -0.3, 0.0, 0.4, 0.0, 1.0);
    const JointVector to = from + joints(0.5, -0.1, 0.2, 0.0, 0.0, 0.05, -0.3);
    const SynchronizedMove move(from, to, kSpeed, kAccel);
    THEN("T is the trapezoid time of the 0.5 rad joint") {
      CHECK(move.duration() == Approx(0.75).margin(1e-12));
    }
    THEN("it starts at from, ends at to, and the slowest joint is half-way at T/2") {
      CHECK(move.position(0.0) == from);
      CHECK(move.position(-1.0) == from);
      CHECK((move.position(move.duration()) - to).norm() < 1e-15);
      CHECK(move.position(5.0) == to);
      CHECK(move.position(0.375)(0) == Approx(0.1 + 0.25).margin(1e-12));
      // End of the slowest joint's ramp: 0.5 a t^2 = 0.5 * 4 * 0.25^2 = 0.125 rad travelled.
      CHECK(move.position(0.25)(0) == Approx(0.1 + 0.125).margin(1e-12));
    }
    THEN("each joint's cruise speed c makes its own trapezoid last T: D = c (T - c/a)") {
      const JointVector distance = (to - from).cwiseAbs();
      for (int i = 0; i < kJointCount; ++i) {
        const double c = move.cruise_speed()(i);
        INFO("joint " << i);
        CHECK(c * (move.duration() - c / kAccel(i)) == Approx(distance(i)).margin(1e-12));
        CHECK(c <= kSpeed(i) + 1e-12);
      }
      CHECK(move.cruise_speed()(0) == Approx(1.0).margin(1e-12));  // the slowest joint cruises at v
    }
  }
  GIVEN("a joint with a lower speed limit that becomes the slowest") {
    JointVector speed = kSpeed;
    speed(3) = 0.25;
    const JointVector from = JointVector::Zero();
    const JointVector to = joints(0.5, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0);
    const SynchronizedMove move(from, to, speed, kAccel);
    THEN("T = 0.2/0.25 + 0.25/4 = 0.8625 s, longer than the 0.75 s of the farther joint") {
      CHECK(move.duration() == Approx(0.8625).margin(1e-12));
    }
  }
  GIVEN("only short moves, all on the triangle branch") {
    const JointVector from = JointVector::Zero();
    const JointVector to = joints(0.0, 0.1, -0.04, 0.0, 0.0, 0.0, 0.0);
    const SynchronizedMove move(from, to, kSpeed, kAccel);
    THEN("T = 2 sqrt(0.1 / 4) and the slowest joint peaks at a T / 2 = sqrt(a D) = 0.632 rad/s") {
      CHECK(move.duration() == Approx(0.316227766016838).margin(1e-12));
      CHECK(std::abs(move.velocity(move.duration() / 2)(1)) == Approx(std::sqrt(0.4)).margin(1e-9));
    }
  }
  GIVEN("a move that goes nowhere") {
    const JointVector q = joints(0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    const SynchronizedMove move(q, q, kSpeed, kAccel);
    THEN("it takes no time") {
      CHECK(move.duration() == 0.0);
      CHECK(move.position(0.1) == q);
    }
  }
}

SCENARIO("the synchronised trajectory respects every joint's limits along the way") {
  JointVector speed = kSpeed;
  JointVector accel = kAccel;
  speed(2) = 0.6;
  accel(5) = 1.5;
  const JointVector from = joints(0.0, 0.5, -0.2, 0.1, 0.0, 0.3, -1.0);
  const JointVector to = joints(0.9, 0.2, 0.3, 0.15, -0.02, -0.1, 0.2);
  const SynchronizedMove move(from, to, speed, accel);
  constexpr double kDt = 1e-3;  // the simulator's 1 kHz
  const int steps = static_cast<int>(std::ceil(move.duration() / kDt));

  double worst_speed_ratio = 0.0;
  double worst_accel_ratio = 0.0;
  double worst_velocity_mismatch = 0.0;
  bool monotonic = true;
  JointVector previous = move.position(0.0);
  JointVector previous_velocity = JointVector::Zero();
  for (int k = 1; k <= steps; ++k) {
    const double t = k * kDt;
    const JointVector q = move.position(t);
    const JointVector v = (q - previous) / kDt;  // finite difference, independent of velocity()
    const JointVector dv = (v - previous_velocity) / kDt;
    for (int i = 0; i < kJointCount; ++i) {
      worst_speed_ratio = std::max(worst_speed_ratio, std::abs(v(i)) / speed(i));
      // Finite-difference acceleration of a piecewise-quadratic path is exact inside a phase and
      // averages across a phase change, so it never exceeds a either.
      if (k >= 2) {
        worst_accel_ratio = std::max(worst_accel_ratio, std::abs(dv(i)) / accel(i));
      }
      const double direction = to(i) - from(i);
      if ((q(i) - previous(i)) * direction < -1e-15) {
        monotonic = false;
      }
      const double mid = t - 0.5 * kDt;
      worst_velocity_mismatch =
          std::max(worst_velocity_mismatch, std::abs(move.velocity(mid)(i) - v(i)));
    }
    previous = q;
    previous_velocity = v;
  }
  THEN("no joint exceeds its speed or acceleration, and none turns back") {
    CHECK(worst_speed_ratio <= 1.0 + 1e-9);
    CHECK(worst_accel_ratio <= 1.0 + 1e-6);
    CHECK(monotonic);
  }
  THEN("velocity() is the derivative of position()") {
    // The mid-point of a 1 ms step matches the difference quotient to O(a dt) at a phase change.
    CHECK(worst_velocity_mismatch <= 4.0 * kDt);
  }
  THEN("all joints arrive together at T, none earlier") {
    const JointVector before_end = move.position(move.duration() - 1e-3);
    for (int i = 0; i < kJointCount; ++i) {
      INFO("joint " << i);
      CHECK(std::abs(before_end(i) - to(i)) > 0.0);
    }
    CHECK((move.position(move.duration()) - to).norm() < 1e-15);
    CHECK(move.velocity(0.0).isZero());
    CHECK(move.velocity(move.duration()).isZero());
  }
}
