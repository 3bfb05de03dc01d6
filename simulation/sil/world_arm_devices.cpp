#include "simulation/sil/world_arm_devices.hpp"

#include <stdexcept>

#include "drivers/cyton/mx_control_table.hpp"

namespace fidseek::sim::sil {

namespace {

std::array<WorldJointServo, kArmJoints> make_joints(const ArmCalibration& calibration,
                                                    const JointVector& q,
                                                    const ServoModels& models) {
  const auto joint = [&](std::size_t j) {
    return WorldJointServo(static_cast<std::uint8_t>(j), calibration[j],
                           q(static_cast<Eigen::Index>(j)), models[j]);
  };
  return {joint(0), joint(1), joint(2), joint(3), joint(4), joint(5), joint(6)};
}

dynamixel::MxServoConfig gripper_config(std::uint16_t model) {
  dynamixel::MxServoConfig config;
  config.id = static_cast<std::uint8_t>(kArmJoints);  // id 7 (reference "Bus")
  config.model = model;
  config.initial_position = kGripperInitTick;
  return config;
}

}  // namespace

WorldArmDevices::WorldArmDevices(WorldLink& link, const ArmCalibration& calibration,
                                 const ServoModels& models, int protocol)
    : link_(link),
      joints_(make_joints(calibration, link.arm_state().position, models)),
      gripper_(gripper_config(models[kArmJoints])),
      bus_(protocol) {
  for (WorldJointServo& joint : joints_) {
    if (!bus_.attach(joint)) {
      throw std::logic_error("world arm devices: bus full");
    }
  }
  if (!bus_.attach(gripper_)) {
    throw std::logic_error("world arm devices: bus full");
  }
}

void WorldArmDevices::receive(double now_s, const std::uint8_t* data, std::size_t n,
                              dynamixel::DynamixelBus::ReplyBytes& replies) {
  if (last_time_s_ >= 0.0 && now_s > last_time_s_) {
    gripper_.advance(now_s - last_time_s_);
  }
  if (last_time_s_ < 0.0 || now_s > last_time_s_) {
    last_time_s_ = now_s;
  }
  if (n == 0) {
    return;
  }
  const ArmState arm = link_.arm_state();
  for (std::size_t j = 0; j < kArmJoints; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    joints_[j].set_present(arm.position(i), arm.velocity(i));
  }
  bus_.receive(data, n, replies);
  bool changed = false;
  for (WorldJointServo& joint : joints_) {
    changed = joint.take_command_changed() || changed;
  }
  if (!changed) {
    return;
  }
  JointVector goal;
  JointVector speed;
  for (std::size_t j = 0; j < kArmJoints; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    goal(i) = joints_[j].goal_rad();
    speed(i) = joints_[j].speed_limit_rad_s();
  }
  link_.command_arm(goal, speed);
  ++arm_commands_;
}

}  // namespace fidseek::sim::sil
