#pragma once
// Configuration of the Cyton 1500 arm driver: a plain struct whose defaults come from
// reference/cyton-dynamixel.md (one public controller config; tune per robot).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "drivers/cyton/joint_calibration.hpp"

namespace fidseek::drivers::cyton {

inline constexpr std::size_t kJointCount = 7;
inline constexpr std::size_t kServoCount = 8;  // seven joints + the gripper
inline constexpr std::uint8_t kGripperId = 7;
// Servo id of joint j is j (reference "Bus").
[[nodiscard]] constexpr std::uint8_t joint_servo_id(std::size_t joint) {
  return static_cast<std::uint8_t>(joint);
}
// "shoulder_roll", ..., "wrist_roll"; "gripper" for index 7; "unknown" beyond.
[[nodiscard]] const char* servo_name(std::size_t index);

// expected_models entry meaning "any MX model" (MX-28, MX-64 or MX-106: 4096 ticks per turn).
inline constexpr std::uint16_t kAnyMxModel = 0;

struct CytonConfig {
  std::string device = "/dev/ttyUSB0";
  int baud = 1000000;

  // Per-joint ticks init/min/max from the public controller config (reference "Bus").
  std::array<JointCalibration, kJointCount> joints{{{2037, 323, 3751},
                                                    {2067, 888, 3246},
                                                    {2050, 876, 3229},
                                                    {2070, 845, 3296},
                                                    {2037, 655, 3175},
                                                    {2050, 741, 3335},
                                                    {2040, 334, 3747}}};
  JointCalibration gripper{1902, 360, 3440};

  // Model Number each servo must report (ids 0..7); kAnyMxModel accepts any MX.
  std::array<std::uint16_t, kServoCount> expected_models{kAnyMxModel, kAnyMxModel, kAnyMxModel,
                                                         kAnyMxModel, kAnyMxModel, kAnyMxModel,
                                                         kAnyMxModel, kAnyMxModel};
  bool require_gripper = true;

  // Time one reply may take to arrive (wire time at 1 Mbps is tens of microseconds; a USB
  // adapter with its latency timer at 1 ms adds ~1 ms), and attempts after the first.
  unsigned reply_timeout_ms = 20;
  unsigned retries = 2;
  unsigned write_timeout_ms = 20;

  // Return Delay Time written at start-up (x 2 us): 0, per the reference's timing notes.
  std::uint8_t return_delay = 0;

  // The servos' firmware: 1 = protocol 1.0 (MX), 2 = protocol 2.0 (MX(2.0)); a bus speaks one.
  int protocol = 1;
};

// Throws std::invalid_argument naming the first bad field (start-up only).
void validate(const CytonConfig& config);

}  // namespace fidseek::drivers::cyton
