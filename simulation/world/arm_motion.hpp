#pragma once
// Execution of arm commands by the simulated servos: each joint moves toward its goal position
// at its commanded moving speed, accelerating and braking at a stated acceleration, and stops
// exactly on the goal (the emulated Dynamixel behaviour: goal position + moving speed, register
// 30 and 32 of the MX control table).
//
// Per joint and step h, with e the distance left to the goal and u the speed toward it:
//   u' = max(u - a h, min(v_cmd, u + a h, u_b)),
//   u_b = (-a h + sqrt(a^2 h^2 + 8 a (e - u h / 2))) / 2   (from u_b^2 = 2 a (e - (u + u_b) h / 2):
//         the fastest speed at the end of the step that still stops on the goal braking at a),
// the joint advancing by the exact integral of the velocity over the step (ramp.hpp), and
// stopping on the goal when it reaches it. This is the time-optimal trapezoid to within one
// step: T = D / v + v / a when D >= v^2 / a, else 2 sqrt(D / a).
// Goals are clamped to the joint limits, as the servos' angle limits do.
//
// The honest servo (hard worlds): the servo's own limits need not be the planner's. The
// profile above runs at min(commanded speed, max_speed) with the servo's acceleration, and the
// horn follows that profile through the position loop as a first-order lag of time constant
// tau (a P-only MX position loop driving the arm's link inertia):
//   q' = q + (r - q) (1 - exp(-h / tau)),  r the profile position at the end of the step,
// so a ramp is tracked tau behind and a stop is reached ~3 tau late. tau = 0 is the ideal
// servo (q = r). The joint counts as arrived once |r - q| < kLagArrived.

#include "simulation/world/tool_kinematics.hpp"

#include <limits>

namespace fidseek::sim {

struct ArmDynamics {
  // rad/s^2, the planner's value (algorithms/kinematics/arm_config.hpp max_accel: no public
  // source gives one; 4 rad/s^2 reaches 1 rad/s in 0.25 s), so that by default the servos
  // execute exactly the trapezoids the planner times.
  double acceleration = 4.0;
  // Joint limits (rad) from the Cyton 1500 URDF (reference/cyton-dynamixel.md).
  JointVector lower_limit =
      (JointVector() << -2.618, -1.8326, -1.8326, -1.8326, -1.8326, -1.8326, -2.618).finished();
  JointVector upper_limit =
      (JointVector() << 2.618, 1.8326, 1.8326, 1.8326, 1.8326, 1.8326, 2.618).finished();
  // The servo's own velocity limit (rad/s); a commanded speed above it is not reached.
  double max_speed = std::numeric_limits<double>::infinity();
  // Position-loop time constant tau (s), see above; 0: the horn is on the profile.
  double position_lag = 0.0;
};

// |profile - horn| below which a lagging joint has arrived (rad): 0.1 urad, 30 nm at the tool.
inline constexpr double kLagArrived = 1e-7;

class ArmMotion {
 public:
  ArmMotion(const ArmDynamics& dynamics, const JointVector& initial);

  // Goal positions (rad, clamped to the limits) and moving speeds (rad/s, > 0; a speed <= 0
  // holds the joint where it is, braking).
  void command(const JointVector& goal, const JointVector& speed);
  // Advances every joint by h > 0 s; returns whether any joint moved.
  bool step(double h);

  // The horn's position (what the servo reports) and its velocity over the last step.
  [[nodiscard]] const JointVector& position() const { return position_; }
  [[nodiscard]] const JointVector& velocity() const { return velocity_; }
  // The profile the position loop follows (equal to position() for an ideal servo).
  [[nodiscard]] const JointVector& profile() const { return profile_; }
  [[nodiscard]] const JointVector& goal() const { return goal_; }
  [[nodiscard]] bool moving() const;

 private:
  [[nodiscard]] bool step_profile(double h);

  ArmDynamics dynamics_;
  JointVector profile_;
  JointVector profile_velocity_ = JointVector::Zero();
  JointVector position_;
  JointVector velocity_ = JointVector::Zero();
  double lag_step_ = -1.0;  // h of the cached lag factor
  double lag_gain_ = 1.0;   // 1 - exp(-h / tau)
  JointVector goal_;
  JointVector speed_ = JointVector::Zero();
};

}  // namespace fidseek::sim
