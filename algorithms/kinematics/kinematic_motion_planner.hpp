#pragma once
// The motion planner the search's iterative retiming (paper alg. 2) consults for delta_k: the
// MotionTime seam of algorithms/common/motion_time.hpp, implemented with the Cyton kinematics.
//
//   KinematicMotionPlanner planner(arm, PlannerConfig{});   // start-up: may throw
//   planner.set_start(q_at_t0);                             // arm joints at the plan's start
//   planner.begin();                                        // each retiming pass
//   MoveTime m = planner.next(s_hat_k);                     // k = 0, 1, ...
//
// A target is a ground-plane point of the base frame B at the plan's start (the fiducial
// position, metres); the tool goes to search_height above it, pointing straight down. For each
// target: ToolDownIk warm-started from the previous configuration (on failure, retried once
// from ToolDownIk::ready_seed), then a SynchronizedMove from the previous to the new joints
// (trapezoids synchronised to the slowest joint, joint_trapezoid.hpp), and
//
//   delta_k = T_move + settle_time.
//
// An unreachable target returns {false, 0} and leaves the previous configuration in place.
// begin() and next() do not allocate.

#include "algorithms/common/geometry.hpp"
#include "algorithms/common/motion_time.hpp"
#include "algorithms/common/tool_aim.hpp"
#include "algorithms/kinematics/arm_config.hpp"
#include "algorithms/kinematics/inverse_kinematics.hpp"
#include "algorithms/kinematics/joint_trapezoid.hpp"
#include "algorithms/kinematics/joint_vector.hpp"
#include "algorithms/kinematics/reach.hpp"

namespace fidseek::kinematics {

struct PlannerConfig {
  // Tool origin above the ground while searching, m (see kDefaultSearchHeight).
  double search_height = kDefaultSearchHeight;
  // Time the arm is given at each point before the next move, s: the MX servos' position loop
  // settles small moves within a few tens of ms; 0.1 s adds margin for link vibration on the
  // moving base and for the sensor's response. Re-measure on the robot.
  double settle_time = 0.10;
  IkOptions ik;
  // When valid, targets outside this reach (reach.hpp: the annulus and bearing sector the
  // mission's reach test uses) are refused without an IK solve: algorithm 1 only searches
  // where the fiducial is in reach, and a failing IK is the planner's most expensive call.
  ReachLimits reach;
};

class KinematicMotionPlanner {
 public:
  // Throws std::invalid_argument on a bad arm configuration, IK options or planner values.
  KinematicMotionPlanner(const ArmConfig& arm, const PlannerConfig& config);

  // The arm's joints at the plan's start t0 (clamped to the limits). Defaults to ready_seed()
  // of a point straight out to +y of the mount until set.
  void set_start(const JointVector& joints_at_t0);

  // Back to the configuration at t0, for a new pass over the sequence.
  void begin();

  // Move time to the next target (see the top of this file).
  [[nodiscard]] MoveTime next(const Vec2& target_base);
  // The same for a tilted tool (tool_aim.hpp): the tool at search_height above the ground
  // crossing moved by search_height * lean, its axis along the beam. The reach test applies to
  // the tool point; the IK decides the rest (the Cyton's wrist limits the lean it can take).
  [[nodiscard]] MoveTime next(const ToolAim& target_base);

  // Joints after the last reachable target (the start after begin()).
  [[nodiscard]] const JointVector& joints() const { return current_; }
  // The move next() last planned (a zero move after begin() or an unreachable target): the
  // simulator executes it with SynchronizedMove::position(t), then holds for settle_time.
  [[nodiscard]] const SynchronizedMove& last_move() const { return last_move_; }
  // The IK result of the last next() call, for diagnostics.
  [[nodiscard]] const IkResult& last_ik() const { return last_ik_; }

  // The tool target (B) the planner solves for a ground point: (x, y, search_height).
  [[nodiscard]] Vec3 tool_target(const Vec2& target_base) const;
  [[nodiscard]] Vec3 tool_target(const ToolAim& target_base) const;

  [[nodiscard]] const ToolDownIk& ik() const { return ik_; }
  [[nodiscard]] const PlannerConfig& config() const { return config_; }

 private:
  [[nodiscard]] MoveTime move_to(const Vec2& tool_xy, const Vec3& target_arm, const Vec3* axis_arm);

  ToolDownIk ik_;
  PlannerConfig config_;
  JointVector start_;
  JointVector current_;
  SynchronizedMove last_move_;
  IkResult last_ik_;
};

}  // namespace fidseek::kinematics
