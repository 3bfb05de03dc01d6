#pragma once
// Trapezoidal joint moves synchronised to the slowest joint (reference/cyton-dynamixel.md,
// "Motion and inverse kinematics").
//
// One joint moving D = |q_to - q_from| from rest to rest with speed limit v and acceleration a:
//
//   T = D/v + v/a       when D >= v^2/a   (accelerate, cruise at v, decelerate)
//   T = 2 sqrt(D/a)     otherwise         (triangle: v is never reached)
//
// A synchronised move lasts T = max_i T_i. Every joint starts and stops together: joint i keeps
// its own acceleration a_i and cruises at the lower speed c_i that makes its trapezoid last T,
//
//   D_i = c_i (T - c_i/a_i)   =>   c_i = (a_i T - sqrt(a_i^2 T^2 - 4 a_i D_i)) / 2,
//
// so no joint exceeds its v_i or a_i (c_i = v_i for the slowest joint on the trapezoid branch,
// c_i = a_i T / 2 on the triangle branch). Joints with different a_i do not keep a straight
// line in joint space; with equal accelerations the path is close to, but not exactly, straight.
// Nothing here allocates.

#include "algorithms/kinematics/joint_vector.hpp"

namespace fidseek::kinematics {

// Rest-to-rest time of one joint (formula above). distance >= 0, speed > 0, accel > 0.
[[nodiscard]] double trapezoid_time(double distance, double max_speed, double max_accel);

class SynchronizedMove {
 public:
  // A move that stays at zero (duration 0).
  SynchronizedMove();
  SynchronizedMove(const JointVector& from, const JointVector& to, const JointVector& max_speed,
                   const JointVector& max_accel);

  // T = max_i T_i, seconds.
  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] const JointVector& from() const { return from_; }
  [[nodiscard]] const JointVector& to() const { return to_; }
  // Cruise speed c_i of each joint (rad/s, >= 0).
  [[nodiscard]] const JointVector& cruise_speed() const { return cruise_; }

  // Joint positions and velocities t seconds after the move started; before 0 the move has not
  // started (from), after duration() it has arrived (to).
  [[nodiscard]] JointVector position(double t) const;
  [[nodiscard]] JointVector velocity(double t) const;

 private:
  JointVector from_;
  JointVector to_;
  JointVector direction_;  // sign of to - from per joint (0 for a joint that does not move)
  JointVector distance_;   // |to - from|
  JointVector accel_;      // a_i
  JointVector cruise_;     // c_i
  double duration_ = 0.0;
};

}  // namespace fidseek::kinematics
