#include "simulation/sil/serve_status.hpp"

#include <cmath>
#include <cstdio>

namespace fidseek::sim::sil {

namespace {

constexpr double kRestSpeed = 0.0005;  // m/s: rounds to 0 mm/s in a SIP

std::size_t clipped(int written, std::size_t size) {
  if (written < 0 || size == 0) {
    return 0;
  }
  const auto n = static_cast<std::size_t>(written);
  return n < size ? n : size - 1;
}

}  // namespace

BaseStatusKey base_status_key(const ArcosEmulatorStatus& pioneer, const WorldBaseStatus& world) {
  BaseStatusKey key;
  key.session_open = pioneer.session == EmulatorSession::kOpen;
  key.motors_on = world.base.motors_enabled;
  key.e_stop = pioneer.e_stop;
  key.setpoint_v_m_s = world.setpoint.v_m_s;
  key.at_rest = std::fabs(world.base.v_m_s) < kRestSpeed;
  return key;
}

std::size_t format_base_status(double mono_s, const BaseStatusKey& key,
                               const WorldBaseStatus& world, char* out, std::size_t size) {
  const int n = std::snprintf(
      out, size,
      "fidseek-sim serve: base mono_s=%.6f world_s=%.3f session=%s motors=%s e_stop=%s "
      "setpoint_v_m_s=%.4f wheel_v_m_s=%.4f rest=%s x_m=%.4f y_m=%.4f\n",
      mono_s, world.time, key.session_open ? "open" : "closed", key.motors_on ? "on" : "off",
      key.e_stop ? "on" : "off", key.setpoint_v_m_s, world.base.v_m_s, key.at_rest ? "yes" : "no",
      world.true_pose.position.x(), world.true_pose.position.y());
  return clipped(n, size);
}

std::size_t format_sensor_edge(double mono_s, const SensorEdge& edge, char* out, std::size_t size) {
  const int n = std::snprintf(out, size,
                              "fidseek-sim serve: sensor mono_s=%.6f world_s=%.6f edge=%s "
                              "fiducial=%d\n",
                              mono_s, edge.time, edge.rising ? "rising" : "falling",
                              edge.fiducial >= 0 ? edge.fiducial + 1 : 0);  // 1-based, 0: none
  return clipped(n, size);
}

std::size_t format_sensor_hold(double mono_s, bool held, char* out, std::size_t size) {
  const int n = std::snprintf(out, size, "fidseek-sim serve: sensor mono_s=%.6f held=%s\n", mono_s,
                              held ? "on" : "off");
  return clipped(n, size);
}

bool arm_moving(const ArmState& arm) { return (arm.velocity.array().abs() > kArmRestSpeed).any(); }

std::size_t format_arm_status(double mono_s, double world_s, const ArmState& arm, char* out,
                              std::size_t size) {
  const JointVector& q = arm.position;
  const int n = std::snprintf(out, size,
                              "fidseek-sim serve: arm mono_s=%.6f world_s=%.3f moving=%s "
                              "joints_rad=%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n",
                              mono_s, world_s, arm_moving(arm) ? "yes" : "no", q[0], q[1], q[2],
                              q[3], q[4], q[5], q[6]);
  return clipped(n, size);
}

}  // namespace fidseek::sim::sil
