#include "simulation/emulators/dynamixel/dynamixel_emulator.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <stdexcept>

namespace fidseek::sim::dynamixel {

namespace {

MxServoConfig servo_config(const DynamixelEmulatorConfig& config, std::size_t index) {
  MxServoConfig servo;
  servo.id = static_cast<std::uint8_t>(index);
  servo.model = index + 1 == kCytonServoCount ? config.gripper_model : config.joint_model;
  servo.initial_position = config.initial_position[index];
  return servo;
}

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

DynamixelEmulator::DynamixelEmulator(const DynamixelEmulatorConfig& config)
    : servos_{MxServo(servo_config(config, 0)), MxServo(servo_config(config, 1)),
              MxServo(servo_config(config, 2)), MxServo(servo_config(config, 3)),
              MxServo(servo_config(config, 4)), MxServo(servo_config(config, 5)),
              MxServo(servo_config(config, 6)), MxServo(servo_config(config, 7))},
      servo_count_(config.servo_count > kCytonServoCount ? kCytonServoCount : config.servo_count),
      bus_(config.protocol) {
  for (std::size_t i = 0; i < servo_count_; ++i) {
    if (!bus_.attach(servos_[i])) {
      throw std::logic_error("dynamixel emulator: bus full");
    }
  }
}

DynamixelEmulator::~DynamixelEmulator() { stop(); }

MxServo* DynamixelEmulator::find(std::uint8_t id) {
  for (std::size_t i = 0; i < servo_count_; ++i) {
    if (servos_[i].id() == id) {
      return &servos_[i];
    }
  }
  return nullptr;
}

void DynamixelEmulator::serve(double now_s, const std::uint8_t* data, std::size_t n) {
  replies_.clear();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    // Advance first, so a read answered now sees the motion up to now.
    if (last_time_s_ >= 0.0 && now_s > last_time_s_) {
      const double dt = now_s - last_time_s_;
      for (std::size_t i = 0; i < servo_count_; ++i) {
        servos_[i].advance(dt);
      }
    }
    if (last_time_s_ < 0.0 || now_s > last_time_s_) {
      last_time_s_ = now_s;
    }
    bus_.receive(data, n, replies_);
  }
  if (!replies_.empty()) {
    pty_.write(replies_.data(), replies_.size());
  }
}

void DynamixelEmulator::poll(double now_s, int wait_ms) {
  const std::size_t n = pty_.read(input_.data(), input_.size(), wait_ms);
  serve(now_s, input_.data(), n);
}

void DynamixelEmulator::run() {
  try {
    while (running_.load()) {
      // 1 ms wait: requests are answered as they arrive, motion advances at >= 1 kHz when idle.
      const std::size_t n = pty_.read(input_.data(), input_.size(), 1);
      serve(steady_seconds(), input_.data(), n);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "dynamixel emulator on %s stopped: %s\n", port().c_str(), error.what());
    running_.store(false);
  }
}

void DynamixelEmulator::start() {
  if (running_.exchange(true)) {
    return;
  }
  thread_ = std::thread([this] { run(); });
}

void DynamixelEmulator::stop() {
  running_.store(false);
  if (thread_.joinable()) {
    thread_.join();
  }
}

bool DynamixelEmulator::inject_fault(std::uint8_t id, MxFault fault) {
  return with_servo(id, [fault](MxServo& servo) { servo.inject_fault(fault); });
}

bool DynamixelEmulator::clear_faults(std::uint8_t id) {
  return with_servo(id, [](MxServo& servo) { servo.clear_faults(); });
}

DynamixelBus::Statistics DynamixelEmulator::statistics() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return bus_.statistics();
}

}  // namespace fidseek::sim::dynamixel
