#pragma once
// The Cyton's bus as the firmware sees it, over the world's arm: seven WorldJointServos
// (ids 0..6) and the gripper (id 7, a plain MxServo moving on its own: the world has no gripper)
// behind the protocol 1.0 or 2.0 bus (servo_bus.hpp). Pure (no I/O, no clock of its own, no heap
// after construction): WorldArmBus puts it on a pseudo-terminal; a test can feed it packets
// directly.
//
// Per batch of request bytes: the joints' present values are refreshed from one snapshot of the
// world, the bus answers, and if any joint's goal, speed or torque changed, the seven goals and
// speeds go to the world together (WorldLink::command_arm).

#include <array>
#include <cstddef>
#include <cstdint>

#include "simulation/emulators/dynamixel/mx_servo.hpp"
#include "simulation/emulators/dynamixel/servo_bus.hpp"
#include "simulation/sil/servo_calibration.hpp"
#include "simulation/sil/world_joint_servo.hpp"
#include "simulation/sil/world_link.hpp"

namespace fidseek::sim::sil {

// The gripper's resting tick (drivers/cyton/cyton_config.hpp, CytonConfig::gripper init).
inline constexpr std::uint16_t kGripperInitTick = 1902;

class WorldArmDevices {
 public:
  // `link` must outlive the devices; the joints start where the world's arm is.
  // `models`: the Model Number of ids 0..7 (scenario [arm] servo_models); `protocol`: the
  // servos' firmware, 1 or 2 (throws std::invalid_argument otherwise).
  WorldArmDevices(WorldLink& link, const ArmCalibration& calibration,
                  const ServoModels& models = WorldConfig{}.servo_models, int protocol = 1);
  WorldArmDevices(const WorldArmDevices&) = delete;
  WorldArmDevices& operator=(const WorldArmDevices&) = delete;

  // Handles the host's bytes at time now_s (any steady clock; it advances the gripper only) and
  // appends the replies, in bus order, to `replies`.
  void receive(double now_s, const std::uint8_t* data, std::size_t n,
               dynamixel::DynamixelBus::ReplyBytes& replies);

  [[nodiscard]] const dynamixel::DynamixelBus::Statistics& statistics() const {
    return bus_.statistics();
  }
  [[nodiscard]] const WorldJointServo& joint(std::size_t j) const { return joints_[j]; }
  // Goal commands passed on to the world so far.
  [[nodiscard]] std::uint64_t arm_commands() const { return arm_commands_; }

 private:
  WorldLink& link_;
  std::array<WorldJointServo, kArmJoints> joints_;
  dynamixel::MxServo gripper_;
  dynamixel::ServoBus bus_;
  double last_time_s_ = -1.0;
  std::uint64_t arm_commands_ = 0;
};

}  // namespace fidseek::sim::sil
