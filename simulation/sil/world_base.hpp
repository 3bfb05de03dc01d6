#pragma once
// The ARCOS emulator's BaseModel backed by the simulated world: setpoints, motors, E_STOP and
// SETO go to the WorldLink, the SIPs report the world's odometry. The world thread advances the
// world, so advance() does nothing here (the emulator's own clock only paces its SIPs). The
// sonars see `obstacles` (in W) from the base's true pose in the world.

#include <utility>
#include <vector>

#include "simulation/emulators/pioneer/base_model.hpp"
#include "simulation/sil/world_link.hpp"

namespace fidseek::sim::sil {

class WorldBase final : public BaseModel {
 public:
  explicit WorldBase(WorldLink& link, std::vector<ObstacleSegment> obstacles = {})
      : link_(link), obstacles_(std::move(obstacles)) {}

  void set_motors_enabled(bool on) override { link_.set_motors_enabled(on); }
  void set_setpoint(const BaseSetpoint& setpoint) override { link_.set_base_setpoint(setpoint); }
  void emergency_stop() override { link_.emergency_stop(); }
  void reset_odometry() override { link_.reset_odometry(); }
  void advance(double /*dt_s*/) override {}
  [[nodiscard]] BaseModelState state() const override { return link_.base_state(); }
  void sonar_ranges_mm(std::array<std::uint16_t, kSonarCount>& out) const override {
    const WorldBaseStatus world = link_.status();
    fidseek::sim::sonar_ranges_mm(world.true_pose.position.x(), world.true_pose.position.y(),
                                  world.true_pose.heading, obstacles_.data(), obstacles_.size(),
                                  out);
  }

 private:
  WorldLink& link_;
  std::vector<ObstacleSegment> obstacles_;
};

}  // namespace fidseek::sim::sil
