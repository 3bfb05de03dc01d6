// wrap_angle (algorithms/common/angle.hpp): every angle lands in (-pi, pi], a whole number of
// turns from where it started, and the angles already there are left as they are, bit for bit.
#include "algorithms/common/angle.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace fidseek {
namespace {

SCENARIO("an angle is wrapped into (-pi, pi] by whole turns") {
  GIVEN("angles already in (-pi, pi]") {
    for (const double a : {0.0, 1.0, -1.0, 3.0, -3.0, kPi, std::nextafter(-kPi, 0.0)}) {
      CHECK(wrap_angle(a) == a);  // fmod leaves them alone: no rounding at all
    }
  }
  GIVEN("the two ends of the interval") {
    CHECK(wrap_angle(kPi) == kPi);   // pi is in
    CHECK(wrap_angle(-kPi) == kPi);  // -pi is not: it is pi
  }
  GIVEN("angles a turn or more out") {
    // The corrections are exact (Sterbenz), so these hold to the last bit.
    CHECK(wrap_angle(1.5 * kPi) == 1.5 * kPi - 2.0 * kPi);    // -pi/2
    CHECK(wrap_angle(-1.5 * kPi) == -1.5 * kPi + 2.0 * kPi);  // +pi/2
    CHECK(wrap_angle(2.0 * kPi) == 0.0);
    CHECK(wrap_angle(7.0) == 7.0 - 2.0 * kPi);    // 0.7168 rad
    CHECK(wrap_angle(-7.0) == -7.0 + 2.0 * kPi);  // -0.7168 rad
    CHECK(wrap_angle(4.0) == 4.0 - 2.0 * kPi);    // -2.2832 rad
  }
  GIVEN("many turns out") {
    // 100 turns and a quarter: a quarter turn, within the rounding of 100.25 turns in a double.
    const double a = 100.25 * 2.0 * kPi;
    CHECK(wrap_angle(a) == Approx(0.5 * kPi).margin(1e-12));
    CHECK(wrap_angle(-a) == Approx(-0.5 * kPi).margin(1e-12));
  }
  GIVEN("a sweep of angles from -20 to 20 rad") {
    for (double a = -20.0; a <= 20.0; a += 0.01) {
      const double w = wrap_angle(a);
      REQUIRE(w > -kPi);
      REQUIRE(w <= kPi);
      const double turns = (a - w) / (2.0 * kPi);
      REQUIRE(std::abs(turns - std::round(turns)) < 1e-12);  // whole turns only
    }
  }
  GIVEN("no angle at all") {
    CHECK(std::isnan(wrap_angle(std::numeric_limits<double>::quiet_NaN())));
    CHECK(std::isnan(wrap_angle(std::numeric_limits<double>::infinity())));
  }
}

}  // namespace
}  // namespace fidseek
