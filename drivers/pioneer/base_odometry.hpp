#pragma once
// Standard SIPs -> odometry of the base in SI (metres, radians, m/s, rad/s, volts), with the
// 15-bit position unwrap and the controller's conversion factors. Pure, no heap.

#include <cstdint>

#include "drivers/pioneer/arcos_units.hpp"
#include "drivers/pioneer/position_unwrapper.hpp"
#include "drivers/pioneer/standard_sip.hpp"

namespace fidseek::drivers::arcos {

struct BaseOdometry {
  double x_m = 0.0;  // odometric frame of the controller (origin at power-up or SETO)
  double y_m = 0.0;
  double theta_rad = 0.0;  // (-pi, pi], counter-clockwise
  double v_m_s = 0.0;      // (v_left + v_right) / 2
  double w_rad_s = 0.0;    // (v_right - v_left) / track
  double left_wheel_m_s = 0.0;
  double right_wheel_m_s = 0.0;
  double battery_v = 0.0;  // BATTERYX10 when present, else BATTERY
  bool moving = false;     // SIP type 0x33
  bool motors_on = false;  // FLAGS bit 0
  bool e_stop = false;     // FLAGS bits 5-6
  bool left_stalled = false;
  bool right_stalled = false;
  std::uint16_t fault_flags = 0;  // 0 when the controller does not send them
};

class OdometryTracker {
 public:
  explicit OdometryTracker(const ConversionFactors& factors = ConversionFactors{})
      : factors_(factors) {}

  void set_factors(const ConversionFactors& factors) { factors_ = factors; }
  [[nodiscard]] const ConversionFactors& factors() const { return factors_; }

  // Forget the last position (after SETO or a reconnect): the next SIP starts a new track.
  void reset() {
    x_.reset();
    y_.reset();
  }

  [[nodiscard]] BaseOdometry update(const StandardSip& sip) {
    BaseOdometry o;
    o.x_m = position_units_to_m(x_.update(sip.xpos), factors_);
    o.y_m = position_units_to_m(y_.update(sip.ypos), factors_);
    o.theta_rad = angle_units_to_rad(sip.thpos, factors_);
    o.left_wheel_m_s = wheel_units_to_m_s(sip.left_vel, factors_);
    o.right_wheel_m_s = wheel_units_to_m_s(sip.right_vel, factors_);
    // Differential drive: v = (vl + vr) / 2, w = (vr - vl) / track.
    o.v_m_s = 0.5 * (o.left_wheel_m_s + o.right_wheel_m_s);
    o.w_rad_s = (o.right_wheel_m_s - o.left_wheel_m_s) / factors_.track_m;
    o.battery_v = decivolts_to_volts(sip.has_battery_x10 ? sip.battery_x10 : sip.battery);
    o.moving = sip.type == kSipMoving;
    o.motors_on = (sip.flags & kFlagMotorsOn) != 0;
    o.e_stop = (sip.flags & kFlagEStopMask) != 0;
    o.left_stalled = (sip.stall_bump & kStallLeft) != 0;
    o.right_stalled = (sip.stall_bump & kStallRight) != 0;
    o.fault_flags = sip.has_fault_flags ? sip.fault_flags : 0;
    return o;
  }

 private:
  ConversionFactors factors_;
  PositionUnwrapper x_;
  PositionUnwrapper y_;
};

}  // namespace fidseek::drivers::arcos
