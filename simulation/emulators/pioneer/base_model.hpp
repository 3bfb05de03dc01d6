#pragma once
// What the ARCOS emulator drives: a mobile base that takes setpoints and reports its odometry.
// The emulator knows the protocol, a BaseModel knows the physics (the STYLE.md MobileSim seam),
// so the full simulated world can replace UnicycleBase without touching the protocol code.
// SI units throughout.

#include <array>
#include <cstdint>

#include "simulation/emulators/pioneer/sonar_ring.hpp"

namespace fidseek::sim {

// What the controller holds after VEL/HEAD/RVEL/STOP: a translational speed and either an
// absolute heading to turn to or a rotational rate.
struct BaseSetpoint {
  enum class Rotation { kRate, kHeading };
  double v_m_s = 0.0;
  Rotation rotation = Rotation::kRate;
  double w_rad_s = 0.0;      // used with kRate
  double heading_rad = 0.0;  // used with kHeading, odometric frame
};

// The controller's working motion limits (set by SETV, SETRV, SETA, SETRA), SI.
struct BaseMotionLimits {
  double max_v_m_s = 0.75;
  double max_w_rad_s = 1.745;
  double trans_accel_m_s2 = 0.3;
  double trans_decel_m_s2 = 0.3;
  double rot_accel_rad_s2 = 1.745;
  double rot_decel_rad_s2 = 1.745;
};

struct BaseModelState {
  double x_m = 0.0;  // odometric frame (origin at start or the last reset_odometry())
  double y_m = 0.0;
  double theta_rad = 0.0;  // (-pi, pi]
  double v_m_s = 0.0;
  double w_rad_s = 0.0;
  bool motors_enabled = false;
  bool left_stalled = false;
  bool right_stalled = false;
  double battery_v = 12.5;
};

class BaseModel {
 public:
  virtual ~BaseModel() = default;
  // Motors off: the base does not move and setpoints are not followed.
  virtual void set_motors_enabled(bool on) = 0;
  virtual void set_setpoint(const BaseSetpoint& setpoint) = 0;
  // Stop now, overriding the deceleration limit (E_STOP).
  virtual void emergency_stop() = 0;
  virtual void reset_odometry() = 0;
  // The controller's working limits changed. The emulator already caps the setpoints it passes
  // on; a model that profiles its own speed ramps (UnicycleBase) takes the accelerations too. A
  // model with its own fixed dynamics (the simulated world's base) keeps them: the default.
  virtual void set_motion_limits(const BaseMotionLimits& /*limits*/) {}
  // The 16 sonar ranges (mm, sonar_ring.hpp) from the base's true pose among the model's
  // obstacles. Default: nothing in range (5000 mm, "no echo").
  virtual void sonar_ranges_mm(std::array<std::uint16_t, kSonarCount>& out) const {
    out.fill(kSonarNoEcho_mm);
  }
  virtual void advance(double dt_s) = 0;
  [[nodiscard]] virtual BaseModelState state() const = 0;
};

}  // namespace fidseek::sim
