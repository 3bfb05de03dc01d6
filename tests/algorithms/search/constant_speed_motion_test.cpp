// The constant-speed motion-time model against delta = distance / c + tau and its reach disc.

#include "algorithms/search/constant_speed_motion.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

using fidseek::MoveTime;
using fidseek::Vec2;
using fidseek::search::ConstantSpeedMotion;
using fidseek::search::ConstantSpeedParams;

SCENARIO("moves take distance / speed plus settle time, from the last reachable point") {
  ConstantSpeedParams p;
  p.start = Vec2(0.1, 0.0);
  p.speed = 0.25;
  p.settle_time = 0.3;
  p.reach_centre = Vec2::Zero();
  p.reach_radius = 0.5;
  ConstantSpeedMotion model(p);
  model.begin();
  // 3-4-5 triangle: (0.1, 0) -> (0.4, 0.4) is 0.5 m.
  const MoveTime first = model.next(Vec2(0.4, 0.4));
  CHECK_FALSE(first.reachable);  // |(0.4, 0.4)| = 0.566 > 0.5
  CHECK(first.seconds == 0.0);
  const MoveTime second = model.next(Vec2(0.1, 0.4));  // 0.4 m from the start
  CHECK(second.reachable);
  CHECK(second.seconds == Approx(0.4 / 0.25 + 0.3));
  const MoveTime third = model.next(Vec2(0.4, 0.0));  // 0.5 m from (0.1, 0.4)
  CHECK(third.reachable);
  CHECK(third.seconds == Approx(0.5 / 0.25 + 0.3));
  WHEN("begin() is called again") {
    model.begin();
    THEN("the next move starts from the start point") {
      CHECK(model.next(Vec2(0.1, 0.0)).seconds == Approx(0.3));
    }
  }
}

SCENARIO("a constant-speed model with a nonsense configuration is refused at construction") {
  ConstantSpeedParams zero_speed;
  zero_speed.speed = 0.0;
  ConstantSpeedParams negative_settle;
  negative_settle.settle_time = -1.0;
  ConstantSpeedParams nan_radius;
  nan_radius.reach_radius = std::nan("");
  CHECK_THROWS_AS(ConstantSpeedMotion(zero_speed), std::invalid_argument);
  CHECK_THROWS_AS(ConstantSpeedMotion(negative_settle), std::invalid_argument);
  CHECK_THROWS_AS(ConstantSpeedMotion(nan_radius), std::invalid_argument);
}
