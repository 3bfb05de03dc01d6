#include "firmware/cyton_arm.hpp"

#include <cstdio>

#include "firmware/message_text.hpp"

namespace fidseek::firmware {

CytonArm::CytonArm(const drivers::cyton::CytonConfig& config, drivers::ByteStream* link)
    : client_(link == nullptr ? drivers::cyton::CytonClient(config)
                              : drivers::cyton::CytonClient(config, *link)) {}

DeviceStatus CytonArm::fail(drivers::cyton::CytonStatus status, const char* what) {
  format_message(message_.data(), message_.size(), "%s: %s: %s: %s",
                 client_.config().device.c_str(), what, drivers::cyton::status_name(status),
                 client_.last_error());
  return DeviceStatus::kFault;
}

bool CytonArm::connect() {
  drivers::cyton::CytonStatus status = client_.open();
  if (status != drivers::cyton::CytonStatus::kOk) {
    return fail(status, "open") == DeviceStatus::kOk;
  }
  status = client_.initialise(scan_);
  if (status != drivers::cyton::CytonStatus::kOk) {
    return fail(status, "servo scan") == DeviceStatus::kOk;
  }
  status = client_.set_torque(true);
  if (status != drivers::cyton::CytonStatus::kOk) {
    return fail(status, "torque on") == DeviceStatus::kOk;
  }
  ArmReading reading;
  if (read(reading) != DeviceStatus::kOk) {
    return false;
  }
  message_[0] = '\0';
  return true;
}

DeviceStatus CytonArm::read(ArmReading& reading) {
  const drivers::cyton::CytonStatus status = client_.read_state(state_);
  if (status == drivers::cyton::CytonStatus::kOk ||
      status == drivers::cyton::CytonStatus::kServoFault) {
    for (int j = 0; j < kinematics::kJointCount; ++j) {
      reading.joints(j) = state_.position_rad[static_cast<std::size_t>(j)];
    }
  }
  if (status != drivers::cyton::CytonStatus::kOk) {
    return fail(status, "BULK_READ");
  }
  return DeviceStatus::kOk;
}

DeviceStatus CytonArm::write_goal(const JointVector& goal, const JointVector& speed) {
  drivers::cyton::JointVector position_rad{};
  drivers::cyton::JointVector speed_rad_s{};
  for (int j = 0; j < kinematics::kJointCount; ++j) {
    position_rad[static_cast<std::size_t>(j)] = goal(j);
    speed_rad_s[static_cast<std::size_t>(j)] = speed(j);
  }
  const drivers::cyton::CytonStatus status =
      client_.write_goals(position_rad, speed_rad_s, report_);
  if (status != drivers::cyton::CytonStatus::kOk) {
    return fail(status, "SYNC_WRITE");
  }
  if (report_.any_position_clamped()) {
    ++clamped_goals_;
  }
  return DeviceStatus::kOk;
}

}  // namespace fidseek::firmware
