#pragma once
// The tick <-> radian calibration behind the simulated arm's servos, so that the firmware reads
// and commands the world's joints in its own units. It has to be the firmware's: the defaults
// below are drivers/cyton/cyton_config.hpp's (reference/cyton-dynamixel.md, "Bus"), which
// firmware/fidseek.sim.toml keeps (it has no [cyton.calibration] section); a test in tests/e2e
// checks that the two agree. Pure arithmetic, no heap.
//
//   q = direction * (tick - init) * 2 pi / 4096              (reference "Bus")
//   tick = init + direction * q / (2 pi / 4096)               (the inverse, rounded)

#include <array>
#include <cstdint>

#include "drivers/cyton/joint_calibration.hpp"
#include "simulation/world/tool_kinematics.hpp"

namespace fidseek::sim::sil {

using ArmCalibration = std::array<drivers::cyton::JointCalibration, kArmJoints>;

// MX-28 no-load speed (reference "Units": ~55 rpm at 12 V, 5.8 rad/s): what a Moving Speed of
// 0 ("no limit") means for the simulated joints.
inline constexpr double kMx28NoLoadSpeed = 5.8;

// The Cyton's per-joint ticks init/min/max of the public controller configuration, ids 0..6.
[[nodiscard]] ArmCalibration cyton_default_calibration();

// A world joint angle (rad) as the servo's Present Position register: the inverse of the
// calibration, rounded to the nearest tick and held inside 0..4095 (the register's range).
[[nodiscard]] std::uint16_t present_tick_from_radians(const drivers::cyton::JointCalibration& c,
                                                      double radians);

// A world joint velocity (rad/s, positive = increasing angle) as the Present Speed register
// (positive = increasing ticks, so a reversed joint flips the sign).
[[nodiscard]] std::uint16_t present_speed_from_joint_velocity(
    const drivers::cyton::JointCalibration& c, double radians_per_s);

// Moving Speed register (0.114 rpm per count, bit 10 ignored as in joint mode) as the joint's
// speed limit in rad/s; 0 is "no limit", which the servo runs at its no-load speed.
[[nodiscard]] double joint_speed_from_moving_speed(std::uint16_t count,
                                                   double no_load_speed_rad_s = kMx28NoLoadSpeed);

}  // namespace fidseek::sim::sil
