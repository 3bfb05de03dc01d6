#pragma once
// What fidseek-sim serve --world says on stderr while it runs, one line per change, so that an
// operator or a test can watch the robot from outside the firmware. Tokens are key=value,
// times are CLOCK_MONOTONIC seconds (mono_s, the clock the firmware uses too) and world seconds:
//
//   fidseek-sim serve: base mono_s=.. world_s=.. session=open motors=on e_stop=off
//       setpoint_v_m_s=0.030 wheel_v_m_s=0.0300 rest=no x_m=.. y_m=..      (one line)
//     printed when the session, motors, e-stop flag, speed setpoint or rest changes
//   fidseek-sim serve: sensor mono_s=.. world_s=.. edge=rising fiducial=1
//     every edge the world's optics produce (fiducial: ground truth, which reflector, numbered
//     from 1 as everywhere a person reads it; 0 = none)
//   fidseek-sim serve: arm mono_s=.. world_s=.. moving=no joints_rad=q1,q2,...,q7
//     when the arm starts or stops moving (every joint slower than 1 mrad/s is at rest), with
//     the joint positions the servos report, so a test can see the park pose (every joint 0)
//   fidseek-sim serve: sensor mono_s=.. held=on|off
//     the line forced on (SIGUSR1: a stuck sensor) or released to the world's optics (SIGUSR2)
//
// rest is the wheel speed as the SIP reports it: under 0.5 mm/s rounds to 0 mm/s.

#include <cstddef>

#include "simulation/emulators/pioneer/arcos_emulator.hpp"
#include "simulation/sil/world_link.hpp"

namespace fidseek::sim::sil {

struct BaseStatusKey {
  bool session_open = false;
  bool motors_on = false;
  bool e_stop = false;
  double setpoint_v_m_s = 0.0;
  bool at_rest = true;

  [[nodiscard]] bool operator==(const BaseStatusKey& o) const {
    return session_open == o.session_open && motors_on == o.motors_on && e_stop == o.e_stop &&
           setpoint_v_m_s == o.setpoint_v_m_s && at_rest == o.at_rest;
  }
  [[nodiscard]] bool operator!=(const BaseStatusKey& o) const { return !(*this == o); }
};

[[nodiscard]] BaseStatusKey base_status_key(const ArcosEmulatorStatus& pioneer,
                                            const WorldBaseStatus& world);

// Formats the lines above into out[0 .. size); returns the length (truncated to size - 1).
std::size_t format_base_status(double mono_s, const BaseStatusKey& key,
                               const WorldBaseStatus& world, char* out, std::size_t size);
std::size_t format_sensor_edge(double mono_s, const SensorEdge& edge, char* out, std::size_t size);
std::size_t format_sensor_hold(double mono_s, bool held, char* out, std::size_t size);

// The arm is moving when any joint is faster than kArmRestSpeed.
inline constexpr double kArmRestSpeed = 1e-3;  // rad/s
[[nodiscard]] bool arm_moving(const ArmState& arm);
std::size_t format_arm_status(double mono_s, double world_s, const ArmState& arm, char* out,
                              std::size_t size);

}  // namespace fidseek::sim::sil
