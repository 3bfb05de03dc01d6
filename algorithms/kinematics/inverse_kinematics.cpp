#include "algorithms/kinematics/inverse_kinematics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "algorithms/common/angle.hpp"
#include "algorithms/kinematics/forward_kinematics.hpp"

namespace fidseek::kinematics {

namespace {

constexpr int kTaskRows = 5;

using TaskVector = Eigen::Matrix<double, kTaskRows, 1>;
using TaskJacobian = Eigen::Matrix<double, kTaskRows, kJointCount>;
using TaskMatrix = Eigen::Matrix<double, kTaskRows, kTaskRows>;

double horizontal_norm(const Vec3& v) { return std::hypot(v.x(), v.y()); }

bool at_a_limit(const JointVector& q, const JointVector& lower, const JointVector& upper) {
  constexpr double kAtLimit = 1e-9;
  return ((q - lower).array() <= kAtLimit).any() || ((upper - q).array() <= kAtLimit).any();
}

// dq = J^T (J J^T + lambda^2 I)^-1 e + (I - J# J) pull, J# = J^T (J J^T + lambda^2 I)^-1.
JointVector damped_step(const TaskJacobian& jacobian, const TaskVector& error,
                        const JointVector& pull, double lambda_squared) {
  TaskMatrix damped = jacobian * jacobian.transpose();
  damped.diagonal().array() += lambda_squared;
  const Eigen::LDLT<TaskMatrix> factor(damped);
  const TaskVector pull_in_task = jacobian * pull;
  const TaskVector correction = factor.solve(error - pull_in_task);
  return pull + jacobian.transpose() * correction;
}

}  // namespace

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged:
      return "converged";
    case IkStatus::kOutOfReach:
      return "out of reach";
    case IkStatus::kJointLimit:
      return "joint limit";
    case IkStatus::kNoConvergence:
      return "no convergence";
  }
  return "unknown";
}

ToolDownIk::ToolDownIk(const ArmConfig& config, const IkOptions& options)
    : config_(config), options_(options) {
  if (const char* problem = check_arm_config(config); problem != nullptr) {
    throw std::invalid_argument(problem);
  }
  if (!(options.position_tolerance > 0.0) || !(options.axis_tolerance > 0.0) ||
      !(options.damping >= 0.0) || !(options.axis_weight > 0.0) ||
      !(options.nullspace_gain >= 0.0) || !(options.fade_error > 0.0) ||
      !(options.damping_floor > 0.0) || !(options.max_step > 0.0) || options.max_iterations < 1 ||
      options.stall_iterations < 1) {
    throw std::invalid_argument("IK options out of range");
  }
  mid_ = 0.5 * (config.lower_limit + config.upper_limit);

  // The reach bound assumes the Cyton's structure: shoulder roll about A's z through A's origin,
  // wrist roll about its own z, which is also the tool axis. With the tool pointing down, the
  // wrist_pitch origin is then wrist_drop above the tool, give or take a horizontal offset of
  // at most |o7_xy| + |tool_xy| (the two last offsets turn about the vertical), and the
  // shoulder_pitch origin is on a circle of radius |o2_xy| about A's z at shoulder_height.
  const std::array<JointGeometry, kJointCount>& j = config.joints;
  shoulder_height_ = j[0].origin.z() + j[1].origin.z();
  wrist_drop_ = j[6].origin.z() + config.tool_offset.z();
  double links = 0.0;
  for (std::size_t i = 2; i < 6; ++i) {
    links += j[i].origin.norm();
  }
  reach_bound_ = links + horizontal_norm(j[1].origin) + horizontal_norm(j[6].origin) +
                 horizontal_norm(config.tool_offset);
}

bool ToolDownIk::within_reach_bound(const Vec3& target_arm) const {
  const Vec3 wrist_from_shoulder(target_arm.x(), target_arm.y(),
                                 target_arm.z() + wrist_drop_ - shoulder_height_);
  return wrist_from_shoulder.norm() <= reach_bound_;
}

bool ToolDownIk::within_reach_bound(const Vec3& target_arm, const Vec3& unit_axis) const {
  const Vec3 wrist = target_arm - wrist_drop_ * unit_axis;
  const Vec3 wrist_from_shoulder(wrist.x(), wrist.y(), wrist.z() - shoulder_height_);
  return wrist_from_shoulder.norm() <= reach_bound_;
}

JointVector ToolDownIk::ready_seed(const Vec3& target_arm) const {
  // With roll 0, negative pitches (about +x) swing the arm toward +y of A: a target at bearing
  // b about A's z is faced with roll b - pi/2. The pitches sum to -pi so the tool points down.
  JointVector q = JointVector::Zero();
  q(kShoulderRoll) = wrap_angle(std::atan2(target_arm.y(), target_arm.x()) - 0.5 * kPi);
  q(kShoulderPitch) = -1.0;
  q(kElbowPitch) = -1.2;
  q(kWristPitch) = -(kPi - 2.2);
  return q.cwiseMax(config_.lower_limit).cwiseMin(config_.upper_limit);
}

IkResult ToolDownIk::solve_in_base(const Vec3& target_base, const JointVector& seed) const {
  return solve(base_to_arm(config_.mount, target_base), seed);
}

IkResult ToolDownIk::solve_in_base(const Vec3& target_base, const Vec3& axis_base,
                                   const JointVector& seed) const {
  return solve(base_to_arm(config_.mount, target_base),
               base_to_arm_direction(config_.mount, axis_base), seed);
}

IkResult ToolDownIk::solve(const Vec3& target_arm, const JointVector& seed) const {
  return solve(target_arm, Vec3(0.0, 0.0, -1.0), seed);
}

IkResult ToolDownIk::solve(const Vec3& target_arm, const Vec3& axis_arm,
                           const JointVector& seed) const {
  const JointVector& lower = config_.lower_limit;
  const JointVector& upper = config_.upper_limit;
  const double w = options_.axis_weight;

  IkResult result;
  const JointVector start = seed.cwiseMax(lower).cwiseMin(upper);
  result.joints = start;
  const double axis_length = axis_arm.norm();
  if (!target_arm.allFinite() || !start.allFinite() || !(axis_length > 0.0) ||
      !std::isfinite(axis_length)) {
    result.status = IkStatus::kOutOfReach;
    return result;
  }
  // The tool pointing straight down takes the original tool-down arithmetic exactly (the
  // paper's searches replay bit for bit); any other axis the general one.
  const bool down = axis_arm.x() == 0.0 && axis_arm.y() == 0.0 && axis_arm.z() < 0.0;
  const Vec3 target_axis = down ? Vec3(0.0, 0.0, -1.0) : Vec3(axis_arm / axis_length);
  const bool in_bound =
      down ? within_reach_bound(target_arm) : within_reach_bound(target_arm, target_axis);
  if (!in_bound) {
    result.status = IkStatus::kOutOfReach;
    return result;
  }
  // e1 = A's x off the target axis (A's y for an axis along x), e2 = e1 x d*.
  Vec3 across_1 = Vec3::UnitX() - target_axis.x() * target_axis;
  if (across_1.norm() < 1e-6) {
    across_1 = Vec3::UnitY() - target_axis.y() * target_axis;
  }
  across_1.normalize();
  const Vec3 across_2 = across_1.cross(target_axis);

  JointVector q = start;
  double best_task_error = std::numeric_limits<double>::infinity();
  int since_best = 0;
  for (int iteration = 0;; ++iteration) {
    const ChainState chain = compute_chain(config_, q);
    const Vec3 position_error = target_arm - chain.tool.position;
    const Vec3 axis = chain.tool.rotation.col(2);
    // Rotation vector phi turning the tool axis a onto d*: direction a x d*, angle
    // atan2(|a x d*|, a . d*), taken across d* (phi . e1, phi . e2). For d* = -z: a x d* =
    // (-a_y, a_x, 0), no vertical part, e1 = x, e2 = y.
    Vec2 phi = Vec2::Zero();
    double angle = 0.0;
    if (down) {
      const double sin_angle = horizontal_norm(axis);
      angle = std::atan2(sin_angle, -axis.z());
      if (sin_angle > 1e-15) {
        phi = (angle / sin_angle) * Vec2(-axis.y(), axis.x());
      } else if (angle > 0.5 * kPi) {
        phi = Vec2(angle, 0.0);  // pointing straight up: any horizontal axis turns it down
      }
    } else {
      const Vec3 turn = axis.cross(target_axis);
      const double sin_angle = turn.norm();
      angle = std::atan2(sin_angle, axis.dot(target_axis));
      if (sin_angle > 1e-15) {
        phi = (angle / sin_angle) * Vec2(turn.dot(across_1), turn.dot(across_2));
      } else if (angle > 0.5 * kPi) {
        phi = Vec2(angle, 0.0);  // pointing the opposite way: any axis across d* turns it
      }
    }

    const double position_norm = position_error.norm();
    result.iterations = iteration;
    result.position_error = position_norm;
    result.axis_error = angle;
    if (position_norm <= options_.position_tolerance && angle <= options_.axis_tolerance) {
      result.status = IkStatus::kConverged;
      result.joints = q;
      return result;
    }
    if (iteration == options_.max_iterations) {
      break;
    }
    const double task_error = std::hypot(position_norm, w * angle);
    if (task_error < 0.99 * best_task_error) {
      best_task_error = task_error;
      since_best = 0;
    } else if (++since_best >= options_.stall_iterations) {
      break;
    }

    // J: rows 0-2 d(tool position)/dq, rows 3-4 w * horizontal angular velocity per joint.
    TaskJacobian jacobian;
    for (int i = 0; i < kJointCount; ++i) {
      const Vec3& z = chain.joint_axis[static_cast<std::size_t>(i)];
      const Vec3 lever = chain.tool.position - chain.joint_origin[static_cast<std::size_t>(i)];
      jacobian.block<3, 1>(0, i) = z.cross(lever);
      jacobian(3, i) = w * (down ? z.x() : z.dot(across_1));
      jacobian(4, i) = w * (down ? z.y() : z.dot(across_2));
    }
    TaskVector error;
    error << position_error, w * phi;

    // Near the solution (task error below fade_error) the pull fades out and the damping drops
    // toward damping_floor * lambda: the damped projector leaks lambda^2 (J J^T + lambda^2 I)^-1
    // J pull into the task, and damping slows the last steps to a linear rate near singular
    // configurations; both would hold the error above the tolerance.
    const double fade = std::min(1.0, task_error / options_.fade_error);
    const double lambda = options_.damping * std::max(options_.damping_floor, fade);
    const double lambda_squared = lambda * lambda;
    JointVector pull = (options_.nullspace_gain * fade) * (mid_ - q);

    // Joint limits as an active set: a joint whose step would cross its limit is moved onto the
    // limit and held there; its column leaves J, its motion leaves e, and the step of the other
    // joints is solved again, so the free joints compensate instead of the step being clipped.
    JointVector step = damped_step(jacobian, error, pull, lambda_squared);
    JointVector held_step = JointVector::Zero();
    std::array<bool, kJointCount> held{};
    for (int pass = 0; pass < kJointCount; ++pass) {
      bool newly_held = false;
      for (int i = 0; i < kJointCount; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        if (held[k]) {
          continue;
        }
        if (q(i) + step(i) > upper(i) || q(i) + step(i) < lower(i)) {
          held[k] = true;
          newly_held = true;
          held_step(i) = (q(i) + step(i) > upper(i) ? upper(i) : lower(i)) - q(i);
          error -= jacobian.col(i) * held_step(i);
          jacobian.col(i).setZero();
          pull(i) = 0.0;
        }
      }
      if (!newly_held) {
        break;
      }
      step = damped_step(jacobian, error, pull, lambda_squared);
      for (int i = 0; i < kJointCount; ++i) {
        if (held[static_cast<std::size_t>(i)]) {
          step(i) = held_step(i);
        }
      }
    }
    const double largest = step.cwiseAbs().maxCoeff();
    if (!std::isfinite(largest)) {
      break;
    }
    if (largest > options_.max_step) {
      step *= options_.max_step / largest;
    }
    q = (q + step).cwiseMax(lower).cwiseMin(upper);
  }

  result.status = at_a_limit(q, lower, upper) ? IkStatus::kJointLimit : IkStatus::kNoConvergence;
  result.joints = start;
  return result;
}

}  // namespace fidseek::kinematics
