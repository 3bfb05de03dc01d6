#pragma once
// Inverse kinematics of the Cyton 1500 for a tool position and a tool axis d* (straight down,
// -z, unless a tilted axis is asked for: the 6DOF search, issue 12), by damped least squares
// (Buss; Nakamura & Hanafusa, paper ref. [12]):
//
//   e  = [ p* - p ;  w (phi . e1, phi . e2) ]     5-row task: tool position (3) and the part
//                                                 of the rotation vector phi that turns the
//                                                 tool axis a onto d* across d* (2), e1, e2 an
//                                                 orthonormal pair across d* (e1 = A's x off
//                                                 d*, e2 = e1 x d*: x and y for d* = -z); the
//                                                 rotation about d* (the tool's own axis once
//                                                 it points along d*) is left free
//   J  = [ z_i x (p - o_i) ;  w z_i . e1 ; w z_i . e2 ]   5x7, z_i / o_i joint axis / origin
//   J# = J^T (J J^T + lambda^2 I)^-1
//   dq = J# e + (I - J# J) k (q_mid - q)          redundancy pulls joints toward mid-range
//                                                 (k fades out, lambda drops as |e| < 1 cm)
//   q  = clamp(q + dq, lower, upper)              limits respected at every step
//
// w (axis_weight, metres per radian) makes the two kinds of rows commensurable. Each step is
// scaled down so no joint moves more than max_step. Iteration stops when the position error is
// within position_tolerance and the tool axis within axis_tolerance of d*.
//
// Failures are results: kOutOfReach (outside a geometric bound, no iteration), kJointLimit or
// kNoConvergence (iterations exhausted or stalled). A failed result never carries a joint vector
// that claims to reach the target: its joints are the (clamped) seed, so a careless caller keeps
// the arm where it was. Nothing here allocates.

#include "algorithms/common/geometry.hpp"
#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/joint_vector.hpp"

namespace fidseek::kinematics {

struct IkOptions {
  double position_tolerance = 0.05e-3;  // m
  double axis_tolerance = 1e-4;         // rad, tool axis from straight down
  double damping = 0.005;               // lambda, m (the task rows are metres)
  double axis_weight = 0.1;             // w, m/rad
  double nullspace_gain = 0.1;          // k, fraction of (q_mid - q) offered per iteration
  // Below this task error (m; position and w * axis angle combined) k fades linearly to zero and
  // lambda to damping_floor * damping, so the last iterations converge fast to the tolerance.
  double fade_error = 0.01;
  double damping_floor = 0.1;
  double max_step = 0.3;  // rad, largest joint change per iteration
  int max_iterations = 60;
  // Give up early when the task error has not dropped below 99 % of its best value for this
  // many iterations (pushing into a limit or past the edge of the workspace).
  int stall_iterations = 8;
};

enum class IkStatus {
  kConverged,
  kOutOfReach,     // beyond the stretched arm with the tool down (or a target that is not finite)
  kJointLimit,     // did not converge with at least one joint held at its limit
  kNoConvergence,  // did not converge within max_iterations (or stalled) inside the limits
};

[[nodiscard]] const char* to_string(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kNoConvergence;
  JointVector joints = JointVector::Zero();  // the solution if ok(), else the clamped seed
  int iterations = 0;
  double position_error = 0.0;  // m, at the returned (ok) or last (failed) iterate
  double axis_error = 0.0;      // rad, same iterate
  [[nodiscard]] bool ok() const { return status == IkStatus::kConverged; }
};

class ToolDownIk {
 public:
  // Throws std::invalid_argument on a configuration check_arm_config() rejects or on nonsense
  // options (configuration edge).
  explicit ToolDownIk(const ArmConfig& config, const IkOptions& options = IkOptions{});

  // Tool at target (frame A) pointing down, warm-started from seed.
  [[nodiscard]] IkResult solve(const Vec3& target_arm, const JointVector& seed) const;
  // Tool at target (frame A) with its axis along `axis_arm` (A, any positive length; a zero or
  // non-finite axis is kOutOfReach).
  [[nodiscard]] IkResult solve(const Vec3& target_arm, const Vec3& axis_arm,
                               const JointVector& seed) const;
  // Same with the target (and axis) in the base frame B.
  [[nodiscard]] IkResult solve_in_base(const Vec3& target_base, const JointVector& seed) const;
  [[nodiscard]] IkResult solve_in_base(const Vec3& target_base, const Vec3& axis_base,
                                       const JointVector& seed) const;

  // A cold-start configuration for a target (frame A): the shoulder roll turned toward it and
  // the three pitch joints bent so the tool points roughly down, yaw joints at zero.
  [[nodiscard]] JointVector ready_seed(const Vec3& target_arm) const;

  // False when no configuration with the tool pointing down can put the tool at target_arm:
  // the wrist point (fixed height above a tool pointing down) is farther from the shoulder
  // pitch joint than the sum of the link lengths between them. A necessary condition only.
  [[nodiscard]] bool within_reach_bound(const Vec3& target_arm) const;
  // The same for a tool along a unit axis (the wrist point then lies wrist_drop back along it).
  [[nodiscard]] bool within_reach_bound(const Vec3& target_arm, const Vec3& unit_axis) const;

  [[nodiscard]] const ArmConfig& config() const { return config_; }
  [[nodiscard]] const IkOptions& options() const { return options_; }

 private:
  ArmConfig config_;
  IkOptions options_;
  JointVector mid_;         // (lower + upper) / 2
  double shoulder_height_;  // A's z of the shoulder pitch joint's origin
  double wrist_drop_;       // height of the wrist_roll origin above a down-pointing tool
  double reach_bound_;      // link lengths from the shoulder pitch origin to the wrist
};

}  // namespace fidseek::kinematics
