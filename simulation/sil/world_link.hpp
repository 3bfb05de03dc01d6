#pragma once
// The simulated world behind a mutex: the one object that the emulators' threads (the ARCOS
// controller, the Dynamixel bus) and the world thread share. Everything crosses it as whole
// values under one lock, so an emulator never sees a half-stepped world and a SYNC_WRITE's
// seven goals reach the arm together:
//
//   ARCOS thread  -> setpoint, motors, e-stop, SETO  (odometric frame, as the controller holds
//                                                     them)
//   bus thread    -> joint goals and speeds (rad, rad/s) <- joint positions and velocities
//   world thread  -> advance(dt): applies the held base setpoint as World::command_base, steps
//                    the world (which substeps at its own 1 kHz physics step) and hands back
//                    the sensor edges
//
// The controller's odometric frame is the world's odometry (W) seen from the pose at the last
// SETO (at start-up: the nominal start pose), so after SETO the base reports (0, 0, 0) as a
// real P3-DX does. A rotation-rate setpoint (RVEL) is followed by moving the commanded heading
// on by w dt each step; the world slews its heading at its own turn-rate limit.
//
// An e-stop zeroes the setpoint at once; the world's base then brakes at its stated
// deceleration (BaseDynamics::acceleration, 0.3 m/s^2: from 3 cm/s in 0.1 s), since the world
// has no harder stop. Nothing allocates after construction.

#include <cstdint>
#include <mutex>

#include "simulation/emulators/pioneer/base_model.hpp"
#include "simulation/world/world.hpp"

namespace fidseek::sim::sil {

struct ArmState {
  JointVector position = JointVector::Zero();  // rad, as the servos report them
  JointVector velocity = JointVector::Zero();  // rad/s
};

// What the world thread reports about the base, in W and in the controller's frame.
struct WorldBaseStatus {
  double time = 0.0;      // world time (s)
  BaseModelState base;    // odometric frame, what the SIPs carry
  BaseSetpoint setpoint;  // as the controller holds it
  BasePose true_pose;     // W, ground truth
  bool sensor_output = false;
};

class WorldLink {
 public:
  // `kinematics` must outlive the link. Throws std::invalid_argument on a bad world config.
  WorldLink(const WorldConfig& config, const ToolKinematics& kinematics, std::uint64_t seed);

  // Base side (through WorldBase, from the ARCOS emulator's thread).
  void set_motors_enabled(bool on);
  void set_base_setpoint(const BaseSetpoint& setpoint);
  void emergency_stop();
  void reset_odometry();
  [[nodiscard]] BaseModelState base_state() const;

  // Arm side (the bus thread): goals (rad) and speed limits (rad/s; <= 0 holds the joint).
  void command_arm(const JointVector& goal, const JointVector& speed);
  [[nodiscard]] ArmState arm_state() const;

  // World thread: advances the world by dt seconds under the lock.
  [[nodiscard]] StepResult advance(double dt);

  [[nodiscard]] WorldBaseStatus status() const;

 private:
  [[nodiscard]] BaseModelState base_state_locked() const;
  void apply_base_command(double dt);

  mutable std::mutex mutex_;
  World world_;
  bool motors_enabled_ = false;
  BaseSetpoint setpoint_{};
  BasePose origin_;         // the odometric frame's origin in W (odometry at the last SETO)
  double turn_rate_ = 0.0;  // rad/s of the odometric heading over the last step
};

}  // namespace fidseek::sim::sil
