#include "simulation/sil/world_arm_bus.hpp"

#include <chrono>
#include <cstdio>
#include <exception>

namespace fidseek::sim::sil {

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

WorldArmBus::WorldArmBus(WorldLink& link, const ArmCalibration& calibration,
                         const ServoModels& models, int protocol)
    : devices_(link, calibration, models, protocol) {}

WorldArmBus::~WorldArmBus() { stop(); }

void WorldArmBus::start() {
  if (running_.exchange(true)) {
    return;
  }
  thread_ = std::thread([this] { run(); });
}

void WorldArmBus::stop() {
  running_.store(false);
  if (thread_.joinable()) {
    thread_.join();
  }
}

void WorldArmBus::run() {
  try {
    while (running_.load()) {
      const std::size_t n = pty_.read(input_.data(), input_.size(), 1);
      replies_.clear();
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        devices_.receive(steady_seconds(), input_.data(), n, replies_);
      }
      if (!replies_.empty()) {
        pty_.write(replies_.data(), replies_.size());
      }
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fidseek-sim: the arm's bus on %s stopped: %s\n", port().c_str(),
                 error.what());
    running_.store(false);
  }
}

dynamixel::DynamixelBus::Statistics WorldArmBus::statistics() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return devices_.statistics();
}

std::uint64_t WorldArmBus::arm_commands() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return devices_.arm_commands();
}

}  // namespace fidseek::sim::sil
