#include "simulation/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fidseek::sim {

namespace {

// The bisection halves the substep this many times: 2^-24 of 1 ms is 60 ps.
constexpr int kBisectionSteps = 24;
// One call advances at most this many substeps (over 16 minutes at 1 kHz).
constexpr double kMaxSubsteps = 1e6;

void require(bool condition, const char* what) {
  if (!condition) {
    throw std::invalid_argument(std::string("fidseek::sim::World: ") + what);
  }
}

const WorldConfig& checked(const WorldConfig& config) {
  require(config.physics_step > 0.0 && std::isfinite(config.physics_step),
          "physics_step must be positive");
  require(config.response_time >= 0.0, "response_time must not be negative");
  require(config.collimator.inner_diameter > 0.0 && config.collimator.height > 0.0,
          "collimator dimensions must be positive");
  require(config.beam.radius >= 0.0 && config.beam.max_range > 0.0,
          "beam radius must not be negative and max_range must be positive");
  require(config.base.acceleration > 0.0 && config.base.max_turn_rate > 0.0,
          "base acceleration and max_turn_rate must be positive");
  require(config.arm.acceleration > 0.0, "arm acceleration must be positive");
  require(config.joint_offset_sigma >= 0.0, "joint_offset_sigma must not be negative");
  require(std::abs(config.artifact_roll) < 0.5 && std::abs(config.artifact_pitch) < 0.5 &&
              config.tube_tilt_sigma >= 0.0 && config.tube_tilt_sigma < 0.5,
          "artifact roll and pitch must be under 0.5 rad, tube_tilt_sigma 0 to 0.5");
  require(config.arm.max_speed > 0.0, "servo max_speed must be positive");
  require(config.arm.position_lag >= 0.0 && std::isfinite(config.arm.position_lag),
          "servo position_lag must be finite and not negative");
  require(config.arm_command_latency >= 0.0 && config.arm_command_latency <= kMaxArmCommandLatency,
          "arm_command_latency must be 0 to 0.5 s");
  return config;
}

Beam interpolate(const Beam& a, const Beam& b, double s) {
  Beam out;
  out.origin = a.origin + s * (b.origin - a.origin);
  out.direction = a.direction + s * (b.direction - a.direction);
  return out;
}

}  // namespace

World::World(const WorldConfig& config, const ToolKinematics& kinematics, std::uint64_t seed)
    : config_(checked(config)),
      kinematics_(kinematics),
      collimator_(config.collimator, config.beam),
      base_(config.base, config.base_errors, config.nominal_start, SplitMix64(seed).next()),
      arm_(config.arm, config.initial_joints),
      sensor_(config.response_time, 0.0) {
  // Independent streams from one seed: the base takes the first SplitMix64 output, the arm's
  // joint offsets the second.
  SplitMix64 split(seed);
  (void)split.next();
  Xoshiro256StarStar arm_rng(split.next());
  for (std::size_t j = 0; j < kArmJoints; j += 2) {
    const NormalPair n = standard_normal_pair(arm_rng);
    joint_offsets_(static_cast<Eigen::Index>(j)) = config.joint_offset_sigma * n.first;
    if (j + 1 < kArmJoints) {
      joint_offsets_(static_cast<Eigen::Index>(j + 1)) = config.joint_offset_sigma * n.second;
    }
  }
  place_tubes(split.next());
  lever_ = kinematics_.lever_bound();
  tool_in_base_ = kinematics_.tool_in_base(arm_.position() + joint_offsets_);
  beam_ = beam_at(base_.true_pose(), tool_in_base_);
  visible_ = visible_fiducial(beam_);
  gate_budget_ = gate_margin();
  tool_radius_ = tool_in_base_.position.head<2>().norm();
  if (visible_ >= 0) {
    // A beam on a reflector at power-up: the output follows after the response time.
    condition_fiducial_ = visible_;
    (void)sensor_.set_condition(0.0, true);
  }
}

void World::place_tubes(std::uint64_t tilt_seed) {
  // Plate rotation R = Ry(pitch) Rx(roll) about the fiducials' centroid.
  const FixedVector<Vec2, kMaxFiducials>& f = config_.fiducials;
  Vec3 centroid = Vec3::Zero();
  for (const Vec2& p : f) {
    centroid += Vec3(p.x(), p.y(), 0.0);
  }
  if (!f.empty()) {
    centroid /= static_cast<double>(f.size());
  }
  const double cr = std::cos(config_.artifact_roll);
  const double sr = std::sin(config_.artifact_roll);
  const double cp = std::cos(config_.artifact_pitch);
  const double sp = std::sin(config_.artifact_pitch);
  Mat3 roll;
  roll << 1.0, 0.0, 0.0, 0.0, cr, -sr, 0.0, sr, cr;
  Mat3 pitch;
  pitch << cp, 0.0, sp, 0.0, 1.0, 0.0, -sp, 0.0, cp;
  const Mat3 plate = pitch * roll;
  const bool level = config_.artifact_roll == 0.0 && config_.artifact_pitch == 0.0;
  Xoshiro256StarStar rng(tilt_seed);
  const double alpha = collimator_.acceptance_half_angle();
  const double c = collimator_.clearance();
  const double height = config_.collimator.height;
  for (const Vec2& p : f) {
    const NormalPair n = standard_normal_pair(rng);  // drawn always: one stream per tube
    const Vec3 lean(std::tan(config_.tube_tilt_sigma * n.first),
                    std::tan(config_.tube_tilt_sigma * n.second), 1.0);
    const Vec3 ground(p.x(), p.y(), 0.0);
    const Vec3 reflector = level ? ground : Vec3(centroid + plate * (ground - centroid));
    const Vec3 axis = (plate * lean).normalized();
    const TubePose tube = TubePose::tilted(reflector, axis);
    static_cast<void>(tubes_.push_back(tube));
    const double tilt = std::acos(std::clamp(axis.z(), -1.0, 1.0));
    TubeGate gate;
    gate.opening = tube.upright ? Vec3(p.x(), p.y(), height) : Vec3(reflector + height * axis);
    gate.tan_cone = std::tan(alpha + tilt);
    gate.rise = c * std::sin(tilt);
    static_cast<void>(gates_.push_back(gate));
  }
}

void World::command_base(double speed, double heading) { base_.command(speed, heading); }

void World::command_arm(const JointVector& goal, const JointVector& speed) {
  if (!(config_.arm_command_latency > 0.0)) {
    arm_.command(goal, speed);
    return;
  }
  if (arm_commands_.full()) {
    // More commands in flight than one per control cycle over the longest latency: the oldest
    // reaches the servos now rather than being lost.
    arm_.command(arm_commands_[0].goal, arm_commands_[0].speed);
    arm_commands_.erase(0);
  }
  static_cast<void>(
      arm_commands_.push_back(ArmCommand{time_ + config_.arm_command_latency, goal, speed}));
}

void World::deliver_arm_commands() {
  std::size_t delivered = 0;
  while (delivered < arm_commands_.size() && arm_commands_[delivered].due <= time_) {
    arm_.command(arm_commands_[delivered].goal, arm_commands_[delivered].speed);
    ++delivered;
  }
  for (std::size_t k = 0; k < delivered; ++k) {
    arm_commands_.erase(0);
  }
}

int World::visible_fiducial(const Beam& beam) const {
  const std::size_t n = config_.fiducials.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (collimator_.sees(tubes_[i], beam)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

Beam World::beam_at(const BasePose& pose, const ToolRay& tool) const {
  // Tool ray from B to W at the base pose: p_W = p_b + R(theta) p_B (xy), z unchanged.
  const double c = std::cos(pose.heading);
  const double s = std::sin(pose.heading);
  const Vec3& p = tool.position;
  const Vec3& a = tool.axis;
  Beam beam;
  beam.origin = Vec3(pose.position.x() + c * p.x() - s * p.y(),
                     pose.position.y() + s * p.x() + c * p.y(), p.z());
  beam.direction = Vec3(c * a.x() - s * a.y(), s * a.x() + c * a.y(), a.z());
  return beam;
}

Beam World::beam() const {
  if (beam_current_) {
    return beam_;
  }
  return beam_at(base_.true_pose(), kinematics_.tool_in_base(arm_.position() + joint_offsets_));
}

double World::gate_margin() const {
  // How far the tool point may move before it could enter any fiducial's view (see world.hpp):
  // not seen while d_h > c + (z - H) T; moving by delta changes d_h and z by at most delta, so
  // the margin is min_i (d_h,i - c - (z - H) T) / (1 + T). Zero when gating is off. A tube
  // tilted by theta: the beam is within alpha_max + theta of vertical, T = tan(alpha_max +
  // theta), and it enters the opening disc (centre O_i, within c sin(theta) of O_i's height),
  // so d_h is measured from O_i and z - H becomes z - O_z + c sin(theta).
  if (!config_.proximity_gating || !std::isfinite(lever_) || visible_ >= 0) {
    return 0.0;
  }
  const double c = collimator_.clearance();
  double margin = std::numeric_limits<double>::infinity();
  for (const TubeGate& gate : gates_) {
    const double dx = beam_.origin.x() - gate.opening.x();
    const double dy = beam_.origin.y() - gate.opening.y();
    const double d = std::sqrt(dx * dx + dy * dy);
    const double z_above = beam_.origin.z() - gate.opening.z() + gate.rise;
    margin = std::min(margin, (d - c - z_above * gate.tan_cone) / (1.0 + gate.tan_cone));
  }
  // A micrometre of slack for rounding in the bound.
  return margin - 1e-6;
}

double World::locate_change(const Beam& from, const Beam& to, bool from_visible) const {
  // Invariant: the condition at fraction lo equals from_visible, at hi it does not.
  double lo = 0.0;
  double hi = 1.0;
  for (int k = 0; k < kBisectionSteps; ++k) {
    const double mid = 0.5 * (lo + hi);
    const bool visible = visible_fiducial(interpolate(from, to, mid)) >= 0;
    if (visible == from_visible) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return hi;
}

void World::push_edge(StepResult& result, const SensorEdge& edge) {
  if (!result.edges.push_back(edge)) {
    result.status = StepStatus::kEdgeOverflow;
  }
}

void World::substep(double h, StepResult& result) {
  const double t0 = time_;
  const double t1 = t0 + h;
  const int visible_before = visible_;
  const BasePose pose_before = base_.true_pose();
  const JointVector joints_before = arm_.position();

  if (!arm_commands_.empty()) {
    deliver_arm_commands();
  }
  base_.step(h);
  const bool arm_moved = arm_.step(h);
  time_ = t1;

  if (gate_budget_ > 0.0) {
    // Upper bound on how far the tool point moves between the substep's ends (the optics are
    // evaluated there and on the chord between them): |dp| <= lever * sum |dq_i| along the
    // straight joint-space path, plus the base's translation and its turn acting on the tool's
    // horizontal lever arm (|2 rho sin(dtheta / 2)| <= rho |dtheta|).
    const double joint_travel = (arm_.position() - joints_before).cwiseAbs().sum();
    const double arm_travel = lever_ * joint_travel;
    tool_radius_ += arm_travel;
    const BasePose& pose = base_.true_pose();
    const double base_travel = (pose.position - pose_before.position).norm() +
                               std::abs(pose.heading - pose_before.heading) * tool_radius_;
    gate_budget_ -= arm_travel + base_travel;
  }
  if (gate_budget_ > 0.0) {
    // The beam cannot have reached any reflector: no optics this substep.
    beam_current_ = false;
  } else {
    if (!beam_current_) {
      // Back from gating: the start of this substep, exactly as it would have been computed.
      tool_in_base_ = kinematics_.tool_in_base(joints_before + joint_offsets_);
      beam_ = beam_at(pose_before, tool_in_base_);
    }
    const Beam start = beam_;
    if (arm_moved || !beam_current_) {
      tool_in_base_ = kinematics_.tool_in_base(arm_.position() + joint_offsets_);
    }
    beam_ = beam_at(base_.true_pose(), tool_in_base_);
    beam_current_ = true;
    visible_ = visible_fiducial(beam_);
    gate_budget_ = gate_margin();
    tool_radius_ = tool_in_base_.position.head<2>().norm();

    const bool was_visible = visible_before >= 0;
    const bool is_visible = visible_ >= 0;
    if (was_visible != is_visible) {
      const double fraction = locate_change(start, beam_, was_visible);
      const double t_change = t0 + fraction * h;
      // The edge of the previous condition (if it had lasted long enough) comes first.
      const std::optional<OutputEdge> due = sensor_.set_condition(t_change, is_visible);
      if (due) {
        push_edge(result, SensorEdge{due->time, due->rising, condition_fiducial_});
      }
      if (is_visible) {
        condition_fiducial_ = visible_;
      }
    }
  }
  const std::optional<OutputEdge> due = sensor_.advance_to(t1);
  if (due) {
    push_edge(result, SensorEdge{due->time, due->rising, condition_fiducial_});
  }
}

StepResult World::step(double dt) {
  StepResult result;
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    result.status = StepStatus::kBadDuration;
    return result;
  }
  const double count = std::ceil(dt / config_.physics_step * (1.0 - 1e-12));
  if (count > kMaxSubsteps) {
    result.status = StepStatus::kBadDuration;
    return result;
  }
  const int substeps = count < 1.0 ? 1 : static_cast<int>(count);
  const double h = dt / substeps;
  for (int k = 0; k < substeps; ++k) {
    substep(h, result);
  }
  return result;
}

}  // namespace fidseek::sim
