#include "simulation/world/world.hpp"

#include <cmath>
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
  tool_in_base_ = kinematics_.tool_in_base(arm_.position() + joint_offsets_);
  update_beam();
  visible_ = visible_fiducial(beam_);
  if (visible_ >= 0) {
    // A beam on a reflector at power-up: the output follows after the response time.
    condition_fiducial_ = visible_;
    (void)sensor_.set_condition(0.0, true);
  }
}

void World::command_base(double speed, double heading) { base_.command(speed, heading); }

void World::command_arm(const JointVector& goal, const JointVector& speed) {
  arm_.command(goal, speed);
}

int World::visible_fiducial(const Beam& beam) const {
  const std::size_t n = config_.fiducials.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (collimator_.sees(config_.fiducials[i], beam)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void World::update_beam() {
  // Tool ray from B to W at the true base pose: p_W = p_b + R(theta) p_B (xy), z unchanged.
  const BasePose& pose = base_.true_pose();
  const double c = std::cos(pose.heading);
  const double s = std::sin(pose.heading);
  const Vec3& p = tool_in_base_.position;
  const Vec3& a = tool_in_base_.axis;
  beam_.origin = Vec3(pose.position.x() + c * p.x() - s * p.y(),
                      pose.position.y() + s * p.x() + c * p.y(), p.z());
  beam_.direction = Vec3(c * a.x() - s * a.y(), s * a.x() + c * a.y(), a.z());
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
  const Beam start = beam_;
  const int visible_before = visible_;

  base_.step(h);
  if (arm_.step(h)) {
    tool_in_base_ = kinematics_.tool_in_base(arm_.position() + joint_offsets_);
  }
  update_beam();
  visible_ = visible_fiducial(beam_);
  time_ = t1;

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
