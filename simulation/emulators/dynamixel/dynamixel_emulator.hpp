#pragma once
// The Cyton's Dynamixel bus on a pseudo-terminal: seven MX servos (ids 0..6) and the gripper
// (id 7) behind the protocol 1.0 or 2.0 bus of servo_bus.hpp. A client opens port() exactly as it
// would open /dev/ttyUSB0 (any baud: a pseudo-terminal has no line rate). Either start() a thread
// that serves the bus and advances the servos in real time, or call poll(now) from one's own loop.
// The servos are reached, under the emulator's lock, through with_servo() (fault injection,
// loads, inspection). After construction nothing allocates, so a client's allocation-free path
// can be checked against it.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "drivers/cyton/mx_control_table.hpp"
#include "simulation/emulators/dynamixel/mx_servo.hpp"
#include "simulation/emulators/dynamixel/servo_bus.hpp"
#include "simulation/emulators/pseudo_terminal.hpp"

namespace fidseek::sim::dynamixel {

inline constexpr std::size_t kCytonServoCount = 8;

struct DynamixelEmulatorConfig {
  std::uint16_t joint_model = drivers::dynamixel::mx::model::kMx28;    // ids 0..6
  std::uint16_t gripper_model = drivers::dynamixel::mx::model::kMx28;  // id 7
  std::array<std::uint16_t, kCytonServoCount> initial_position{2048, 2048, 2048, 2048,
                                                               2048, 2048, 2048, 2048};
  // Servos on the bus: ids 0 .. servo_count-1 (fewer than 8 emulates a missing servo).
  std::size_t servo_count = kCytonServoCount;
  // The servos' firmware: 1 (protocol 1.0) or 2 (MX(2.0), protocol 2.0).
  int protocol = 1;
};

class DynamixelEmulator {
 public:
  // Opens the pseudo-terminal; throws std::system_error if it cannot.
  explicit DynamixelEmulator(const DynamixelEmulatorConfig& config = {});
  ~DynamixelEmulator();
  DynamixelEmulator(const DynamixelEmulator&) = delete;
  DynamixelEmulator& operator=(const DynamixelEmulator&) = delete;

  [[nodiscard]] const std::string& port() const { return pty_.slave_path(); }
  void link_to(const std::string& path) { pty_.link_to(path); }

  // Serves the bus from a thread in real time until stop() (or destruction).
  void start();
  void stop();
  [[nodiscard]] bool running() const { return running_.load(); }

  // One step of the loop for callers that own the time: advances the servos to now_s (seconds on
  // any steady clock), then answers the requests that arrive within wait_ms. Use either poll()
  // from one thread or start(), never both.
  void poll(double now_s, int wait_ms = 0);

  // Calls fn(MxServo&) under the lock; false if there is no servo with that id.
  template <typename Fn>
  bool with_servo(std::uint8_t id, Fn&& fn) {
    const std::lock_guard<std::mutex> lock(mutex_);
    MxServo* servo = find(id);
    if (servo == nullptr) {
      return false;
    }
    fn(*servo);
    return true;
  }
  [[nodiscard]] bool inject_fault(std::uint8_t id, MxFault fault);
  [[nodiscard]] bool clear_faults(std::uint8_t id);
  [[nodiscard]] DynamixelBus::Statistics statistics() const;

 private:
  void serve(double now_s, const std::uint8_t* data, std::size_t n);
  [[nodiscard]] MxServo* find(std::uint8_t id);
  void run();

  PseudoTerminal pty_;
  std::array<MxServo, kCytonServoCount> servos_;
  std::size_t servo_count_;
  ServoBus bus_;
  DynamixelBus::ReplyBytes replies_;
  std::array<std::uint8_t, 512> input_{};
  double last_time_s_ = -1.0;
  mutable std::mutex mutex_;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace fidseek::sim::dynamixel
