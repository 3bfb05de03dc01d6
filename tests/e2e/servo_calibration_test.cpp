// The simulated servos speak the firmware's calibration: the same ticks per joint as the
// Cyton driver's defaults, and the reference's unit conversions, derived here by hand.
#include "simulation/sil/servo_calibration.hpp"

#include <catch2/catch.hpp>

#include "drivers/cyton/cyton_config.hpp"
#include "simulation/sil/world_arm_devices.hpp"

using fidseek::drivers::cyton::JointCalibration;
using namespace fidseek::sim::sil;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

SCENARIO("The simulated arm's calibration is the firmware's default") {
  const ArmCalibration sil = cyton_default_calibration();
  const fidseek::drivers::cyton::CytonConfig firmware;
  for (std::size_t j = 0; j < sil.size(); ++j) {
    CAPTURE(j);
    CHECK(sil[j].init == firmware.joints[j].init);
    CHECK(sil[j].min == firmware.joints[j].min);
    CHECK(sil[j].max == firmware.joints[j].max);
  }
  // reference/cyton-dynamixel.md, "Bus": joint 0 init 2037, min 323, max 3751.
  CHECK(sil[0].init == 2037);
  CHECK(sil[0].min == 323);
  CHECK(sil[0].max == 3751);
  CHECK(kGripperInitTick == firmware.gripper.init);
}

SCENARIO("Joint angles become Present Position ticks") {
  GIVEN("a joint with init 2070 (elbow pitch), not reversed") {
    const JointCalibration c{2070, 845, 3296};
    THEN("0 rad is the init tick and pi/4 is 4096/8 = 512 ticks above it") {
      CHECK(present_tick_from_radians(c, 0.0) == 2070);
      CHECK(present_tick_from_radians(c, kPi / 4.0) == 2582);
      CHECK(present_tick_from_radians(c, -kPi / 4.0) == 1558);
    }
    THEN("half a tick (pi/4096 rad) rounds up, a third of one rounds down") {
      CHECK(present_tick_from_radians(c, 0.5001 * 2.0 * kPi / 4096.0) == 2071);
      CHECK(present_tick_from_radians(c, (1.0 / 3.0) * 2.0 * kPi / 4096.0) == 2070);
    }
    THEN("angles past the register's range stay inside 0..4095") {
      CHECK(present_tick_from_radians(c, 4.0 * kPi) == 4095);
      CHECK(present_tick_from_radians(c, -4.0 * kPi) == 0);
    }
  }
  GIVEN("a reversed joint (min > max)") {
    const JointCalibration c{2048, 3000, 1000};
    THEN("a positive angle counts ticks down") {
      CHECK(present_tick_from_radians(c, kPi / 4.0) == 2048 - 512);
    }
  }
}

SCENARIO("Speeds cross the register boundary in the reference's units") {
  WHEN("the firmware writes a Moving Speed") {
    THEN("100 counts are 100 x 0.114 rpm = 11.4 rpm = 1.19381 rad/s") {
      CHECK(joint_speed_from_moving_speed(100) == Approx(11.4 * 2.0 * kPi / 60.0));
      CHECK(joint_speed_from_moving_speed(100) == Approx(1.19381).margin(1e-5));
    }
    THEN("bit 10 is not part of the speed in joint mode") {
      CHECK(joint_speed_from_moving_speed(0x400 | 100) == Approx(1.19381).margin(1e-5));
    }
    THEN("0 means no limit: the MX-28's no-load speed, and nothing runs faster") {
      CHECK(joint_speed_from_moving_speed(0) == Approx(5.8));
      CHECK(joint_speed_from_moving_speed(1023) == Approx(5.8));  // 116.6 rpm = 12.2 rad/s
    }
  }
  WHEN("the world's joint turns at 1 rad/s") {
    // 1 rad/s = 9.5493 rpm = 86.8 counts of 0.11 rpm -> 87; CW (bit 10) when ticks decrease.
    THEN("Present Speed is 87 counts, with the direction bit for a reversed joint") {
      CHECK(present_speed_from_joint_velocity(JointCalibration{2070, 845, 3296}, 1.0) == 87);
      CHECK(present_speed_from_joint_velocity(JointCalibration{2070, 845, 3296}, -1.0) ==
            (0x400 | 87));
      CHECK(present_speed_from_joint_velocity(JointCalibration{2048, 3000, 1000}, 1.0) ==
            (0x400 | 87));
    }
  }
}
