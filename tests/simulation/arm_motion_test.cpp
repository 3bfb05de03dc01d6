// Servo execution: trapezoidal moves with the closed-form durations of
// reference/cyton-dynamixel.md ("T = D/v + v/a when D >= v^2/a, else T = 2 sqrt(D/a)").
#include "simulation/world/arm_motion.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using fidseek::sim::ArmDynamics;
using fidseek::sim::ArmMotion;
using fidseek::sim::JointVector;

namespace {

// Steps of h until the arm stops; returns the time taken (capped at `limit`).
double time_to_arrive(ArmMotion& arm, double h, double limit, double* peak_speed = nullptr) {
  double t = 0.0;
  while (arm.moving() && t < limit) {
    arm.step(h);
    t += h;
    if (peak_speed != nullptr) {
      *peak_speed = std::max(*peak_speed, arm.velocity().cwiseAbs().maxCoeff());
    }
  }
  return t;
}

JointVector one_joint(int index, double value) {
  JointVector q = JointVector::Zero();
  q(index) = value;
  return q;
}

}  // namespace

SCENARIO("a joint moves to its goal on a trapezoid") {
  ArmDynamics dynamics;
  dynamics.acceleration = 4.0;
  GIVEN("a 1 rad move at 1 rad/s and 4 rad/s^2 (D = 1 >= v^2 / a = 0.25)") {
    ArmMotion arm(dynamics, JointVector::Zero());
    arm.command(one_joint(2, 1.0), JointVector::Constant(1.0));
    double peak = 0.0;
    const double t = time_to_arrive(arm, 0.001, 10.0, &peak);
    THEN("it takes T = D / v + v / a = 1.25 s, cruises at 1 rad/s and stops on the goal") {
      REQUIRE(t == Approx(1.25).margin(0.004));
      REQUIRE(peak == Approx(1.0).margin(1e-12));
      REQUIRE(arm.position()(2) == 1.0);
      REQUIRE(arm.velocity()(2) == 0.0);
      REQUIRE(arm.position()(1) == 0.0);
    }
  }
  GIVEN("a 1 rad move observed at half time") {
    ArmMotion arm(dynamics, JointVector::Zero());
    arm.command(one_joint(0, -1.0), JointVector::Constant(1.0));
    for (int k = 0; k < 625; ++k) {
      arm.step(0.001);
    }
    THEN("the trapezoid is symmetric: q(T / 2) = -D / 2") {
      REQUIRE(arm.position()(0) == Approx(-0.5).margin(1e-3));
    }
  }
  GIVEN("a 0.1 rad move (D < v^2 / a: no cruise)") {
    ArmMotion arm(dynamics, JointVector::Zero());
    arm.command(one_joint(4, 0.1), JointVector::Constant(1.0));
    double peak = 0.0;
    const double t = time_to_arrive(arm, 0.001, 10.0, &peak);
    THEN("it takes T = 2 sqrt(D / a) = 0.3162 s with a peak of sqrt(a D) = 0.632 rad/s") {
      REQUIRE(t == Approx(0.3162).margin(0.004));
      REQUIRE(peak == Approx(0.6325).margin(0.005));
      REQUIRE(arm.position()(4) == 0.1);
    }
  }
  GIVEN("a goal beyond the shoulder-pitch limit of 1.8326 rad") {
    ArmMotion arm(dynamics, JointVector::Zero());
    arm.command(one_joint(1, 3.0), JointVector::Constant(1.0));
    (void)time_to_arrive(arm, 0.001, 10.0);
    THEN("the joint stops at the limit") { REQUIRE(arm.position()(1) == 1.8326); }
  }
  GIVEN("a move reversed halfway") {
    ArmMotion arm(dynamics, JointVector::Zero());
    arm.command(one_joint(3, 1.0), JointVector::Constant(1.0));
    for (int k = 0; k < 500; ++k) {
      arm.step(0.001);
    }
    arm.command(JointVector::Zero(), JointVector::Constant(1.0));
    (void)time_to_arrive(arm, 0.001, 10.0);
    THEN("it brakes, comes back and stops on the new goal") {
      REQUIRE(arm.position()(3) == 0.0);
      REQUIRE_FALSE(arm.moving());
    }
  }
}
