#pragma once
// The simple base model behind the ARCOS emulator: a unicycle whose translational and rotational
// speeds follow the setpoint within acceleration limits and the p3dx speed limits, with perfect
// odometry. Heading setpoints are tracked by a proportional turn rate that is also limited so the
// base can stop turning at the target (w <= sqrt(2 a_rot |error|)).

#include <utility>
#include <vector>

#include "simulation/emulators/pioneer/base_model.hpp"

namespace fidseek::sim {

struct UnicycleLimits {
  double max_v_m_s = 1.0;         // MobileSim p3dx (reference "Physical")
  double max_w_rad_s = 1.74;      // MobileSim p3dx
  double trans_accel_m_s2 = 0.3;  // ARCOS p3dx default TransAccel 300 mm/s^2
  double trans_decel_m_s2 = 0.3;
  double rot_accel_rad_s2 = 1.745;  // 100 deg/s^2
  double rot_decel_rad_s2 = 1.745;
  double heading_gain_per_s = 3.0;
  double max_step_s = 0.01;  // integration sub-step
};

class UnicycleBase final : public BaseModel {
 public:
  explicit UnicycleBase(const UnicycleLimits& limits = UnicycleLimits{})
      : physical_(limits), limits_(limits) {}

  void set_motors_enabled(bool on) override;
  void set_setpoint(const BaseSetpoint& setpoint) override { setpoint_ = setpoint; }
  void emergency_stop() override;
  void reset_odometry() override;
  // Speed limits above the physical ones in UnicycleLimits are clamped to them.
  void set_motion_limits(const BaseMotionLimits& limits) override;
  void advance(double dt_s) override;
  [[nodiscard]] BaseModelState state() const override { return state_; }

  [[nodiscard]] const UnicycleLimits& limits() const { return limits_; }

  // Obstacles for the sonars, in the frame the base starts in (SETO does not move them).
  void set_obstacles(std::vector<ObstacleSegment> obstacles) { obstacles_ = std::move(obstacles); }
  void sonar_ranges_mm(std::array<std::uint16_t, kSonarCount>& out) const override;

 private:
  void integrate(double dt);

  UnicycleLimits physical_;  // as constructed
  UnicycleLimits limits_;    // the physical ones narrowed by the controller's working limits
  BaseSetpoint setpoint_{};
  BaseModelState state_{};
  // The pose in the start frame, which SETO does not reset (the sonars see the world).
  double true_x_ = 0.0;
  double true_y_ = 0.0;
  double true_theta_ = 0.0;
  std::vector<ObstacleSegment> obstacles_;
};

}  // namespace fidseek::sim
