#include "drivers/cyton/cyton_config.hpp"

#include <stdexcept>

namespace fidseek::drivers::cyton {

namespace {
constexpr std::array<const char*, kServoCount> kServoNames{
    "shoulder_roll", "shoulder_pitch", "shoulder_yaw", "elbow_pitch",
    "elbow_yaw",     "wrist_pitch",    "wrist_roll",   "gripper"};
}  // namespace

const char* servo_name(std::size_t index) {
  return index < kServoNames.size() ? kServoNames[index] : "unknown";
}

void validate(const CytonConfig& config) {
  if (config.device.empty()) {
    throw std::invalid_argument("cyton config: device is empty");
  }
  if (config.baud <= 0) {
    throw std::invalid_argument("cyton config: baud must be positive");
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (!config.joints[j].valid()) {
      throw std::invalid_argument(std::string("cyton config: joint ") + servo_name(j) +
                                  ": init/min/max ticks must lie in 0..4095, min != max, and "
                                  "init between min and max");
    }
  }
  if (!config.gripper.valid()) {
    throw std::invalid_argument("cyton config: gripper init/min/max ticks are inconsistent");
  }
  if (config.reply_timeout_ms == 0 || config.write_timeout_ms == 0) {
    throw std::invalid_argument("cyton config: timeouts must be at least 1 ms");
  }
  if (config.protocol != 1 && config.protocol != 2) {
    throw std::invalid_argument("cyton config: protocol must be 1 (protocol 1.0) or 2 (2.0)");
  }
  if (config.retries > 10) {
    throw std::invalid_argument("cyton config: more than 10 retries would stall the control loop");
  }
}

}  // namespace fidseek::drivers::cyton
