#include "algorithms/kinematics/joint_trapezoid.hpp"

#include <algorithm>
#include <cmath>

namespace fidseek::kinematics {

double trapezoid_time(double distance, double max_speed, double max_accel) {
  if (distance >= max_speed * max_speed / max_accel) {
    return distance / max_speed + max_speed / max_accel;
  }
  return 2.0 * std::sqrt(distance / max_accel);
}

SynchronizedMove::SynchronizedMove()
    : from_(JointVector::Zero()),
      to_(JointVector::Zero()),
      direction_(JointVector::Zero()),
      distance_(JointVector::Zero()),
      accel_(JointVector::Ones()),
      cruise_(JointVector::Zero()) {}

SynchronizedMove::SynchronizedMove(const JointVector& from, const JointVector& to,
                                   const JointVector& max_speed, const JointVector& max_accel)
    : from_(from), to_(to), accel_(max_accel) {
  const JointVector delta = to - from;
  distance_ = delta.cwiseAbs();
  for (int i = 0; i < kJointCount; ++i) {
    direction_(i) = delta(i) > 0.0 ? 1.0 : (delta(i) < 0.0 ? -1.0 : 0.0);
    duration_ = std::max(duration_, trapezoid_time(distance_(i), max_speed(i), max_accel(i)));
  }
  for (int i = 0; i < kJointCount; ++i) {
    // c_i = (a T - sqrt(a^2 T^2 - 4 a D)) / 2; the discriminant is >= 0 because T >= T_i, and is
    // clamped against rounding for the joint that sets T on the triangle branch.
    const double a = accel_(i);
    const double discriminant =
        std::max(0.0, a * a * duration_ * duration_ - 4.0 * a * distance_(i));
    cruise_(i) = 0.5 * (a * duration_ - std::sqrt(discriminant));
  }
}

JointVector SynchronizedMove::position(double t) const {
  if (t <= 0.0) {
    return from_;
  }
  if (t >= duration_) {
    return to_;
  }
  JointVector q;
  for (int i = 0; i < kJointCount; ++i) {
    const double a = accel_(i);
    const double c = cruise_(i);
    const double ramp = c / a;
    double travelled = 0.0;
    if (t < ramp) {
      travelled = 0.5 * a * t * t;
    } else if (t <= duration_ - ramp) {
      travelled = 0.5 * c * ramp + c * (t - ramp);
    } else {
      const double left = duration_ - t;
      travelled = distance_(i) - 0.5 * a * left * left;
    }
    q(i) = from_(i) + direction_(i) * travelled;
  }
  return q;
}

JointVector SynchronizedMove::velocity(double t) const {
  if (t <= 0.0 || t >= duration_) {
    return JointVector::Zero();
  }
  JointVector v;
  for (int i = 0; i < kJointCount; ++i) {
    const double a = accel_(i);
    const double c = cruise_(i);
    const double ramp = c / a;
    double speed = c;
    if (t < ramp) {
      speed = a * t;
    } else if (t > duration_ - ramp) {
      speed = a * (duration_ - t);
    }
    v(i) = direction_(i) * speed;
  }
  return v;
}

}  // namespace fidseek::kinematics
