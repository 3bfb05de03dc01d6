#pragma once
// WorldArmDevices on a pseudo-terminal, served by an own thread: requests are answered as they
// arrive (1 ms input wait), independent of the world thread's step. The client opens port()
// exactly as it would open the Cyton's /dev/ttyUSB0.

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "simulation/emulators/pseudo_terminal.hpp"
#include "simulation/sil/world_arm_devices.hpp"

namespace fidseek::sim::sil {

class WorldArmBus {
 public:
  // Opens the pseudo-terminal (throws std::system_error if it cannot).
  WorldArmBus(WorldLink& link, const ArmCalibration& calibration,
              const ServoModels& models = WorldConfig{}.servo_models, int protocol = 1);
  ~WorldArmBus();
  WorldArmBus(const WorldArmBus&) = delete;
  WorldArmBus& operator=(const WorldArmBus&) = delete;

  [[nodiscard]] const std::string& port() const { return pty_.slave_path(); }
  void link_to(const std::string& path) { pty_.link_to(path); }

  void start();
  void stop();

  [[nodiscard]] dynamixel::DynamixelBus::Statistics statistics() const;
  [[nodiscard]] std::uint64_t arm_commands() const;

 private:
  void run();

  PseudoTerminal pty_;
  mutable std::mutex mutex_;  // devices_ between the bus thread and statistics()
  WorldArmDevices devices_;
  dynamixel::DynamixelBus::ReplyBytes replies_;
  std::array<std::uint8_t, 512> input_{};
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace fidseek::sim::sil
