// MX units, joint calibration and status error names. Expected values are closed forms from
// reference/cyton-dynamixel.md: angle = (tick - init) 2 pi / 4096 (negated if min > max), moving
// speed 0.114 rpm per count, present speed 0.11 rpm per count and load 0.1 % per count with
// bit 10 = CW.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>

#include "drivers/cyton/joint_calibration.hpp"
#include "drivers/cyton/mx_units.hpp"
#include "drivers/cyton/status_error.hpp"

namespace dxl = fidseek::drivers::dynamixel;
namespace mx = fidseek::drivers::dynamixel::mx;
using fidseek::drivers::cyton::JointCalibration;
using fidseek::drivers::cyton::ticks_from_radians;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

SCENARIO("ticks and radians with the public controller calibration") {
  GIVEN("joint 0: init 2037, min 323, max 3751") {
    const JointCalibration joint{2037, 323, 3751};
    THEN("init is 0 rad and a quarter turn is 1024 ticks") {
      REQUIRE(joint.radians_from_ticks(2037) == 0.0);
      REQUIRE(joint.radians_from_ticks(2037 + 1024) == Approx(kPi / 2).margin(1e-12));
      REQUIRE(ticks_from_radians(joint, -kPi / 2).tick == 2037 - 1024);
      REQUIRE_FALSE(ticks_from_radians(joint, -kPi / 2).clamped);
    }
    THEN("the limits are (323 - 2037) and (3751 - 2037) ticks") {
      REQUIRE(joint.min_angle() == Approx((323.0 - 2037.0) * 2 * kPi / 4096));
      REQUIRE(joint.max_angle() == Approx((3751.0 - 2037.0) * 2 * kPi / 4096));
    }
    WHEN("3 rad is asked (2037 + 1955.7 ticks, beyond 3751)") {
      const auto goal = ticks_from_radians(joint, 3.0);
      THEN("the goal is clamped to 3751 and the clamp reported") {
        REQUIRE(goal.tick == 3751);
        REQUIRE(goal.clamped);
        REQUIRE(goal.valid);
      }
    }
    WHEN("NaN is asked") {
      const auto goal = ticks_from_radians(joint, std::nan(""));
      THEN("it is invalid") { REQUIRE_FALSE(goal.valid); }
    }
  }
  GIVEN("a reversed joint: init 2048, min 3000, max 1000") {
    const JointCalibration joint{2048, 3000, 1000};
    THEN("increasing ticks are decreasing angles") {
      REQUIRE(joint.reversed());
      REQUIRE(joint.radians_from_ticks(2048 + 512) == Approx(-kPi / 4));
      REQUIRE(ticks_from_radians(joint, kPi / 4).tick == 2048 - 512);
      REQUIRE(joint.min_angle() == Approx(-(3000.0 - 2048.0) * 2 * kPi / 4096));
      REQUIRE(joint.max_angle() == Approx((2048.0 - 1000.0) * 2 * kPi / 4096));
      REQUIRE(ticks_from_radians(joint, 2.0).tick == 1000);
      REQUIRE(ticks_from_radians(joint, 2.0).clamped);
    }
  }
  THEN("inconsistent calibrations are invalid") {
    REQUIRE_FALSE((JointCalibration{100, 200, 300}.valid()));   // init outside
    REQUIRE_FALSE((JointCalibration{200, 200, 200}.valid()));   // min == max
    REQUIRE_FALSE((JointCalibration{200, 100, 5000}.valid()));  // beyond 4095
    REQUIRE((JointCalibration{2048, 3000, 1000}.valid()));
  }
}

SCENARIO("moving speed counts") {
  THEN("1 rad/s is 60 / (2 pi 0.114) = 83.77, so 84 counts") {
    const auto speed = mx::moving_speed_from_rad_per_s(1.0);
    REQUIRE(speed.count == 84);
    REQUIRE_FALSE(speed.clamped);
    REQUIRE(mx::rad_per_s_from_moving_speed(84) == Approx(84 * 0.114 * 2 * kPi / 60));
  }
  THEN("0, negative and NaN speeds never become 0 (no limit) but 1, flagged") {
    REQUIRE(mx::moving_speed_from_rad_per_s(0.0).count == 1);
    REQUIRE(mx::moving_speed_from_rad_per_s(0.0).clamped);
    REQUIRE(mx::moving_speed_from_rad_per_s(-1.0).count == 1);
    REQUIRE(mx::moving_speed_from_rad_per_s(std::nan("")).count == 1);
    // 0.005 rad/s = 0.42 counts: slower than the servo can be told.
    REQUIRE(mx::moving_speed_from_rad_per_s(0.005).count == 1);
    REQUIRE(mx::moving_speed_from_rad_per_s(0.005).clamped);
  }
  THEN("beyond 1023 counts (12.2 rad/s) is clamped to 1023") {
    REQUIRE(mx::moving_speed_from_rad_per_s(100.0).count == 1023);
    REQUIRE(mx::moving_speed_from_rad_per_s(100.0).clamped);
  }
}

SCENARIO("present speed and load carry the direction in bit 10") {
  THEN("100 counts CCW is 11 rpm, CW the same negated") {
    REQUIRE(mx::rad_per_s_from_present_speed(100) == Approx(11.0 * 2 * kPi / 60));
    REQUIRE(mx::rad_per_s_from_present_speed(1024 + 100) == Approx(-11.0 * 2 * kPi / 60));
    REQUIRE(mx::present_speed_from_rad_per_s(-11.0 * 2 * kPi / 60) == 1024 + 100);
  }
  THEN("500 counts CW is -50 % of maximum torque") {
    REQUIRE(mx::load_fraction_from_present_load(1024 + 500) == Approx(-0.5));
    REQUIRE(mx::present_load_from_load_fraction(0.25) == 250);
  }
}

SCENARIO("status error bits by name") {
  char text[128];
  THEN("each bit has its reference name") {
    REQUIRE(std::string(dxl::status_error_name(1U << 6U)) == "instruction");
    REQUIRE(std::string(dxl::status_error_name(1U << 5U)) == "overload");
    REQUIRE(std::string(dxl::status_error_name(1U << 4U)) == "checksum");
    REQUIRE(std::string(dxl::status_error_name(1U << 3U)) == "range");
    REQUIRE(std::string(dxl::status_error_name(1U << 2U)) == "overheating");
    REQUIRE(std::string(dxl::status_error_name(1U << 1U)) == "angle limit");
    REQUIRE(std::string(dxl::status_error_name(1U << 0U)) == "input voltage");
  }
  THEN("0x24 formats as overload and overheating, 0 as none, 0x7F as all seven") {
    const std::size_t length = dxl::format_status_error(0x24, text, sizeof text);
    REQUIRE(length == std::strlen(text));
    REQUIRE(std::string(text) == "overload, overheating");
    (void)dxl::format_status_error(0x00, text, sizeof text);
    REQUIRE(std::string(text) == "none");
    (void)dxl::format_status_error(0x7F, text, sizeof text);
    REQUIRE(std::string(text) ==
            "instruction, overload, checksum, range, overheating, angle limit, input voltage");
  }
  THEN("a small buffer is cut, terminated, and the full length returned") {
    char small[5];
    REQUIRE(dxl::format_status_error(0x24, small, sizeof small) == 21);
    REQUIRE(std::string(small) == "over");
  }
}
