#pragma once
// The simulated world: true base motion, arm execution and collimator optics, advanced in fixed
// physics steps, with the sensor's output edges timestamped exactly.
//
// Per physics substep of length h (<= physics_step):
//   1. the base and the arm advance (base_motion.hpp, arm_motion.hpp);
//   2. the true beam is computed: tool ray = FK(q + joint offsets) in B, placed at the true base
//      pose in W;
//   3. the optical condition (the beam reaches some fiducial's reflector, collimator.hpp) is
//      evaluated at the end of the substep; if it differs from the start, the change is located
//      by bisection on the beam interpolated linearly between the two ends (the tool moves at
//      most ~0.5 mm per millisecond, so the chord is the path to well under a micrometre);
//   4. the sensor's response time turns condition changes into output edges
//      (sensor_response.hpp).
// A condition that starts and ends inside one substep is not seen; with substeps no longer than
// the response time such a pulse would not reach the sensor output anyway.
//
// Proximity gating (cost only, same results): a seen beam is within alpha_max of vertical and
// crosses the opening within c = R - r_b of the axis, so its tool point at height z lies within
// c + (z - H) tan(alpha_max) of the axis horizontally. While the tool is farther than that from
// every fiducial by a margin, the world only accumulates an upper bound on the tool's motion
// (base translation and rotation, joint speeds times the kinematics' lever bound) and evaluates
// the kinematics again when the bound could have used up the margin.
//
// Everything random comes from the run's seed, split into independent streams for the base's
// per-run errors and jitter and the arm's joint offsets: one seed, one byte-identical run.
// Nothing is allocated after construction.

#include <array>
#include <cstdint>
#include "algorithms/common/fixed_vector.hpp"
#include "simulation/world/arm_motion.hpp"
#include "simulation/world/base_motion.hpp"
#include "simulation/world/collimator.hpp"
#include "simulation/world/sensor_response.hpp"
#include "simulation/world/tool_kinematics.hpp"

#include <cstddef>
#include <cstdint>

namespace fidseek::sim {

constexpr std::size_t kMaxFiducials = 16;
constexpr std::size_t kMaxEdgesPerStep = 16;
// Arm commands in flight on the bus: one per 10 ms control cycle over kMaxArmCommandLatency.
constexpr double kMaxArmCommandLatency = 0.5;  // s
constexpr std::size_t kMaxArmCommandsInFlight = 64;

// Model Number register values the arm's servos report, ids 0..7 ([arm] servo_models).
using ServoModels = std::array<std::uint16_t, 8>;

struct WorldConfig {
  FixedVector<Vec2, kMaxFiducials> fiducials;  // p_i in W (m)
  // MX-28 29, MX-64 310, MX-106 320 (reference/cyton-dynamixel.md "Bus"); the Cyton 1500's
  // servos per joint are not documented, so the default is MX-28 everywhere.
  ServoModels servo_models{29, 29, 29, 29, 29, 29, 29, 29};
  CollimatorGeometry collimator;
  BeamModel beam;
  double response_time = 0.001;  // s, see sensor_response.hpp
  BaseDynamics base;
  BaseErrorModel base_errors;
  BasePose nominal_start;  // where the robot believes it starts (W)
  ArmDynamics arm;
  // rad per joint: MX position resolution is 0.088 deg per count and a Cyton's zero ticks are
  // set by hand against the URDF to about 2 counts, so sigma = 0.2 deg (0.0035 rad).
  double joint_offset_sigma = 0.0035;
  JointVector initial_joints = JointVector::Zero();
  // Time from the mission's arm command to the servos acting on it (s): the control cycle's
  // write slot, the bus transfer at the configured baud, and the servos' return delay. 0 is
  // the ideal bus. At most kMaxArmCommandLatency.
  double arm_command_latency = 0.0;
  // Tilted tubes (issue 12, tilted.toml). The artifact plate's roll about W's x (the track) and
  // pitch about W's y (rad): a plate on a shop floor is not level, and the floor under the
  // robot is the reference. The plate turns about the fiducials' centroid, so the reflectors
  // rise and fall with it (1 deg over 0.5 m is 9 mm). Each tube's own lean from the plate's
  // normal, per axis (rad, sigma; drawn per run from the seed's own stream): a
  // tube pressed into a drilled plate by hand, not glued upright.
  double artifact_roll = 0.0;
  double artifact_pitch = 0.0;
  double tube_tilt_sigma = 0.0;
  double physics_step = 0.001;  // s, the longest substep (1 kHz)
  // Skip the kinematics and the optics while the tool provably cannot reach any fiducial's
  // acceptance cone (see world.cpp); the edges are bit-identical either way.
  bool proximity_gating = true;
};

struct SensorEdge {
  double time = 0.0;  // s, exact (output changes at this instant)
  bool rising = false;
  int fiducial = -1;  // the fiducial whose reflector was seen (ground truth, not for the mission)
};

enum class StepStatus {
  kOk,
  kBadDuration,   // dt not finite, not positive or over 1e6 substeps: nothing advanced
  kEdgeOverflow,  // more edges than kMaxEdgesPerStep: the extra edges are missing from `edges`
};

struct StepResult {
  StepStatus status = StepStatus::kOk;
  FixedVector<SensorEdge, kMaxEdgesPerStep> edges;
};

class World {
 public:
  // `kinematics` must outlive the world. Throws std::invalid_argument on a nonsense
  // configuration (edge of the simulator: start-up).
  World(const WorldConfig& config, const ToolKinematics& kinematics, std::uint64_t seed);

  // Mission commands; they hold until replaced. An arm command reaches the servos
  // arm_command_latency after it is given (at the first substep that starts at or after then).
  void command_base(double speed, double heading);
  void command_arm(const JointVector& goal, const JointVector& speed);

  // Advances the world by dt seconds in ceil(dt / physics_step) equal substeps.
  [[nodiscard]] StepResult step(double dt);

  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] const BasePose& true_base_pose() const { return base_.true_pose(); }
  // What the robot knows of its base: dead-reckoned wheel odometry in W.
  [[nodiscard]] const BasePose& odometry() const { return base_.odometry(); }
  [[nodiscard]] double wheel_speed() const { return base_.wheel_speed(); }
  [[nodiscard]] const Vec2& true_base_velocity() const { return base_.true_velocity(); }
  // Joint angles as the servos report them (without the unknown offsets).
  [[nodiscard]] const JointVector& joints() const { return arm_.position(); }
  [[nodiscard]] const JointVector& joint_velocities() const { return arm_.velocity(); }
  [[nodiscard]] bool arm_moving() const { return arm_.moving(); }
  [[nodiscard]] const JointVector& joint_offsets() const { return joint_offsets_; }
  [[nodiscard]] const BaseRunErrors& base_run_errors() const { return base_.run_errors(); }
  // The true beam in W now (computed on demand while gating skips the kinematics).
  [[nodiscard]] Beam beam() const;
  [[nodiscard]] bool sensor_output() const { return sensor_.output(); }
  [[nodiscard]] const WorldConfig& config() const { return config_; }
  [[nodiscard]] const Collimator& collimator() const { return collimator_; }
  // Where each tube stands in this run (reflector and axis, W), in the order of the fiducials.
  [[nodiscard]] const FixedVector<TubePose, kMaxFiducials>& tubes() const { return tubes_; }
  // Index of the first fiducial whose reflector the beam reaches, or -1.
  [[nodiscard]] int visible_fiducial(const Beam& beam) const;

 private:
  void place_tubes(std::uint64_t tilt_seed);
  void substep(double h, StepResult& result);
  void deliver_arm_commands();
  [[nodiscard]] Beam beam_at(const BasePose& pose, const ToolRay& tool) const;
  [[nodiscard]] double gate_margin() const;
  [[nodiscard]] double locate_change(const Beam& from, const Beam& to, bool from_visible) const;
  static void push_edge(StepResult& result, const SensorEdge& edge);

  WorldConfig config_;
  const ToolKinematics& kinematics_;
  Collimator collimator_;
  BaseMotion base_;
  ArmMotion arm_;
  struct ArmCommand {
    double due = 0.0;
    JointVector goal = JointVector::Zero();
    JointVector speed = JointVector::Zero();
  };
  FixedVector<ArmCommand, kMaxArmCommandsInFlight> arm_commands_;  // in order of `due`
  JointVector joint_offsets_ = JointVector::Zero();
  FixedVector<TubePose, kMaxFiducials> tubes_;
  // Per tube, for the gate: the opening's centre (W), tan(alpha_max + tilt) and the opening
  // disc's vertical half-extent c sin(tilt).
  struct TubeGate {
    Vec3 opening = Vec3::Zero();
    double tan_cone = 0.0;
    double rise = 0.0;
  };
  FixedVector<TubeGate, kMaxFiducials> gates_;
  SensorResponse sensor_;
  double time_ = 0.0;
  ToolRay tool_in_base_;
  Beam beam_;
  int visible_ = -1;             // fiducial seen by the optical condition now
  int condition_fiducial_ = -1;  // fiducial of the last condition change to "seen"
  bool beam_current_ = true;     // tool_in_base_ and beam_ describe the present state
  double gate_budget_ = 0.0;     // tool motion (m) that cannot yet bring any fiducial in view
  double lever_ = 0.0;           // m per rad (ToolKinematics::lever_bound)
  double tool_radius_ = 0.0;     // bound on the tool's horizontal distance from the base origin
};

}  // namespace fidseek::sim
