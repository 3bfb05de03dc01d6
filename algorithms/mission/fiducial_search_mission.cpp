#include "algorithms/mission/fiducial_search_mission.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "algorithms/kinematics/forward_kinematics.hpp"

namespace fidseek::mission {

namespace {

// A servo's moving speed of 0 means "no limit" on the MX series: never command it for a joint
// that is meant to move slowly. Joints that do not move get this floor, which is harmless.
constexpr double kMinJointSpeed = 0.01;  // rad/s
// After a plan that found no reachable point, wait this long before planning again.
constexpr double kReplanBackoff = 0.1;  // s

kinematics::ReachLimits checked_reach(const MissionConfig& config) {
  const kinematics::ToolDownIk ik(config.arm, config.planner.ik);
  kinematics::ReachOptions options = config.reach;
  options.tool_height = config.planner.search_height;
  const kinematics::ReachLimits reach = kinematics::compute_reach(ik, options);
  if (!reach.valid) {
    throw std::invalid_argument(
        "mission: the arm cannot reach the search height with the tool pointing down in the "
        "configured bearing sector (check arm mount, planner.search_height and reach sector)");
  }
  return reach;
}

void check_config(const MissionConfig& config) {
  if (config.fiducials.empty()) {
    throw std::invalid_argument("mission: no fiducials configured");
  }
  if (!std::isfinite(config.base_speed) || !std::isfinite(config.base_heading)) {
    throw std::invalid_argument("mission: base speed and heading must be finite");
  }
  if (config.sample_count == 0 || config.sample_count > kMaxPlanPoints) {
    throw std::invalid_argument("mission: sample_count must be 1 .. 256");
  }
  if (!(config.grid_pitch > 0.0) || !(config.start_position_sigma >= 0.0) ||
      !(config.start_velocity_sigma >= 0.0) || !(config.sensor_stuck_after > 0.0)) {
    throw std::invalid_argument(
        "mission: grid_pitch and sensor_stuck_after must be positive, sigmas non-negative");
  }
  if (!search::valid(config.bayesian.search, search::kBayesianPointCapacity) ||
      !(config.bayesian.speed_scale_sigma >= 0.0) || !(config.bayesian.heading_sigma >= 0.0) ||
      !(config.bayesian.replan_ratio >= 0.0) || !(config.bayesian.aim_sigma >= 0.0) ||
      !(config.bayesian.path_observation_spacing >= 0.0)) {
    throw std::invalid_argument(
        "mission: bayesian parameters out of range (detection radius > 0, probability in (0, 1], "
        "1 .. 32 points, settle time > 0, sigmas, replan ratio and path observation spacing >= "
        "0)");
  }
  const TiltConfig& tilt = config.tilt;
  if (!(tilt.lean.sigma > 0.0) || !std::isfinite(tilt.lean.sigma) || !(tilt.lean.step >= 0.0) ||
      !(tilt.lean.tube_height > 0.0) || !(tilt.lean_step > 0.0) ||
      tilt.lean_rings > search::kMaxLeanRings || !(tilt.spiral_lean > 0.0) ||
      !(tilt.spiral_lean < 0.5) || !tilt.lean.mean.allFinite()) {
    throw std::invalid_argument(
        "mission: 6DOF parameters out of range (lean sigma, steps and tube height > 0, at most 2 "
        "lean rings, spiral lean 0 to 0.5)");
  }
  if (!tilt.tube_leans.empty() && tilt.tube_leans.size() != config.fiducials.size()) {
    throw std::invalid_argument("mission: tube_leans must give one lean per fiducial, or none");
  }
  const double max_lean = std::tan(kMaxSurveyedLeanRad);  // the leans are tangents
  for (const Vec2& lean : tilt.tube_leans) {
    if (!lean.allFinite() || !(lean.cwiseAbs().maxCoeff() <= max_lean)) {
      throw std::invalid_argument("mission: a surveyed tube lean is not finite or over 0.5 rad");
    }
  }
  if (search::spiral_point_count(config.spiral) == 0 ||
      search::spiral_point_count(config.spiral) > search::kDefaultSpiralCapacity) {
    throw std::invalid_argument("mission: the spiral parameters give no points or more than 64");
  }
}

// The stochastic method's filter is the paper's (Sigma_ww per step); the bayesian method and
// its spiral control use the distance-driven one.
const estimation::FilterParams& filter_params(const MissionConfig& config) {
  return config.method == SearchMethod::kStochastic ? config.filter : config.bayesian.filter;
}

// The planner refuses points outside the mission's reach without solving IK for them.
kinematics::PlannerConfig planner_with_reach(const kinematics::PlannerConfig& planner,
                                             const kinematics::ReachLimits& reach) {
  kinematics::PlannerConfig with_reach = planner;
  with_reach.reach = reach;
  return with_reach;
}

}  // namespace

FiducialSearchMission::FiducialSearchMission(const MissionConfig& config)
    : FiducialSearchMission(config, (check_config(config), checked_reach(config))) {}

FiducialSearchMission::FiducialSearchMission(const MissionConfig& config,
                                             const kinematics::ReachLimits& reach)
    : config_(config),
      reach_(reach),
      planner_(config.arm, planner_with_reach(config.planner, reach)),
      filter_(estimation::Vec4::Zero(), estimation::Mat4::Identity(), filter_params(config)),
      rng_(config.seed) {
  check_config(config);
  if (!reach_.valid) {
    throw std::invalid_argument("mission: the reach limits given are not valid");
  }
  if (config.method == SearchMethod::kBayesian6dof) {
    tilt_belief_ = std::make_unique<TiltBeliefType>();
    tilt_plan_ = std::make_unique<TiltPlanType>();
  }
}

bool FiducialSearchMission::uses_belief() const { return mission::uses_belief(config_.method); }

bool FiducialSearchMission::tilts_tool() const {
  return config_.method == SearchMethod::kBayesian6dof ||
         config_.method == SearchMethod::kSpiral6dof;
}

std::size_t FiducialSearchMission::intercepted_count() const {
  return static_cast<std::size_t>(std::count_if(
      records_.begin(), records_.end(),
      [](const FiducialRecord& r) { return r.state == FiducialState::kIntercepted; }));
}

double FiducialSearchMission::believed_heading(const MissionInputs& in) const {
  return in.base.valid ? in.base.heading : config_.base_heading;
}

Vec2 FiducialSearchMission::believed_base_position(double t, const MissionInputs& in) const {
  if (uses_filter(config_.method)) {
    // The filter's constant-velocity prediction of the mean (eq. 3 without the noise term).
    return filter_.position() + filter_.velocity() * (t - filter_time_);
  }
  if (in.base.valid) {
    // Odometry at the step time, moved back or forward to t along the heading.
    const Vec2 direction(std::cos(in.base.heading), std::sin(in.base.heading));
    return in.base.position + direction * (in.base.speed * (t - in.time));
  }
  const Vec2 direction(std::cos(config_.base_heading), std::sin(config_.base_heading));
  return config_.start_position + direction * (config_.base_speed * (t - start_time_));
}

std::optional<estimation::PositionMarginal> FiducialSearchMission::belief_base_moments(
    double t, const MissionInputs& in) const {
  if (!uses_belief() || !belief_active_) {
    return std::nullopt;
  }
  const search::BeliefMoments error =
      tilt_belief_ ? tilt_belief_->error_moments() : belief_.moments();
  if (!(error.total > 0.0)) {
    return std::nullopt;  // every hypothesis missed: nothing left to describe
  }
  const Mat2 g = error_growth().map(t - filter_time_);
  return estimation::PositionMarginal{believed_base_position(t, in) + g * error.mean,
                                      g * error.covariance * g.transpose()};
}

Vec2 FiducialSearchMission::fiducial_in_base(std::size_t i, double t,
                                             const MissionInputs& in) const {
  return rotate(-believed_heading(in), config_.fiducials[i] - believed_base_position(t, in));
}

bool FiducialSearchMission::in_reach(std::size_t i, double t, const MissionInputs& in) const {
  return kinematics::within_reach(reach_, config_.arm.mount, fiducial_in_base(i, t, in));
}

double FiducialSearchMission::along_drive(const Vec2& point_base) const {
  const Vec2 from_mount = point_base - kinematics::mount_axis_in_base(config_.arm.mount);
  return config_.base_speed >= 0.0 ? from_mount.x() : -from_mount.x();
}

bool FiducialSearchMission::passed(std::size_t i, double t, const MissionInputs& in) const {
  return along_drive(fiducial_in_base(i, t, in)) < 0.0 && !in_reach(i, t, in);
}

bool FiducialSearchMission::ahead_of_reach(std::size_t i, double t, const MissionInputs& in) const {
  const Vec2 point = fiducial_in_base(i, t, in);
  const double along = along_drive(point);
  if (!(along > 0.0) || in_reach(i, t, in)) {
    return false;
  }
  // Will it cross the reach as the base drives on? Walk it back along the drive, 5 mm a step,
  // to an outer radius past abeam of the mount axis (kinematics/reach.hpp: nothing farther is
  // in reach). A sideways correction can put it where it never will.
  const Vec2 back(config_.base_speed >= 0.0 ? -1.0 : 1.0, 0.0);
  constexpr double kStep = 0.005;  // m, under the reach's own 1 cm scan
  for (double s = kStep; s <= along + reach_.outer_radius; s += kStep) {
    if (kinematics::within_reach(reach_, config_.arm.mount, point + s * back)) {
      return true;
    }
  }
  return false;
}

Vec2 FiducialSearchMission::base_velocity_in_base(const MissionInputs& in) const {
  if (!config_.compensate_base_motion) {
    return Vec2::Zero();
  }
  if (uses_filter(config_.method)) {
    return rotate(-believed_heading(in), filter_.velocity());
  }
  return Vec2(config_.base_speed, 0.0);
}

void FiducialSearchMission::emit(MissionOutputs& out, EventKind kind, double t, int point, int code,
                                 const Vec2& position) {
  MissionEvent event;
  event.kind = kind;
  event.time = t;
  event.fiducial = current_ < records_.size() ? static_cast<int>(current_) : -1;
  event.point = point;
  event.code = code;
  event.position = position;
  if (!out.events.push_back(event)) {
    out.events_overflowed = true;
  }
}

void FiducialSearchMission::start(const MissionInputs& in, MissionOutputs& out) {
  records_.clear();
  for (std::size_t i = 0; i < config_.fiducials.size(); ++i) {
    static_cast<void>(records_.push_back(FiducialRecord{}));  // same capacity as fiducials
  }
  const double c = std::cos(config_.base_heading);
  const double s = std::sin(config_.base_heading);
  estimation::Vec4 x0;
  x0 << config_.start_position.x(), config_.base_speed * c, config_.start_position.y(),
      config_.base_speed * s;
  const double var_p = config_.start_position_sigma * config_.start_position_sigma;
  const double var_v = config_.start_velocity_sigma * config_.start_velocity_sigma;
  estimation::Mat4 p0 = estimation::Vec4(var_p, var_v, var_p, var_v).asDiagonal();
  if (config_.method != SearchMethod::kStochastic) {
    // The velocity prior along and across the track: the distance scale's and the heading's
    // uncertainty times the commanded speed (BayesianConfig), rotated into W.
    const double speed = std::abs(config_.base_speed);
    const double along = std::max(1e-5, config_.bayesian.speed_scale_sigma * speed);
    const double across = std::max(1e-5, config_.bayesian.heading_sigma * speed);
    Mat2 r;
    r << c, -s, s, c;
    const Mat2 v = r * Vec2(along * along, across * across).asDiagonal() * r.transpose();
    const int iv[2] = {estimation::StateIndex::kVx, estimation::StateIndex::kVy};
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        p0(iv[i], iv[j]) = v(i, j);
      }
    }
  }
  filter_ = estimation::ConstantVelocityFilter(x0, p0, filter_params(config_));
  belief_active_ = false;
  path_observed_ = false;
  filter_time_ = in.time;
  pending_ = PendingObservation{};
  start_time_ = in.time;
  previous_time_ = in.time;
  previous_joints_ = in.arm.joints;
  current_ = 0;
  stage_ = Stage::kWaitForReach;
  waypoints_.clear();
  retry_after_ = 0.0;
  approach_failure_told_ = false;
  phase_ = MissionPhase::kRunning;
  emit(out, EventKind::kRunStarted, in.time);
}

void FiducialSearchMission::stop(MissionPhase phase, EventKind why, double t, MissionOutputs& out) {
  phase_ = phase;
  waypoints_.clear();
  next_waypoint_ = 0;
  reached_waypoints_ = 0;
  emit(out, why, t);
}

void FiducialSearchMission::step(const MissionInputs& in, MissionOutputs& out) {
  out.events.clear();
  out.events_overflowed = false;
  out.arm.send = false;
  if (phase_ == MissionPhase::kIdle) {
    start(in, out);
  }
  if (phase_ == MissionPhase::kRunning) {
    if (in.request == OperatorRequest::kAbort) {
      stop(MissionPhase::kAborted, EventKind::kRunAborted, in.time, out);
    } else {
      // A sensor that stays on is not an endless series of hits: it is a fault.
      if (in.sensor_level) {
        if (sensor_on_since_ < 0.0) {
          sensor_on_since_ = in.edges.empty() ? in.time : in.edges.back().time;
        } else if (in.time - sensor_on_since_ > config_.sensor_stuck_after) {
          stop(MissionPhase::kFaulted, EventKind::kSensorStuck, in.time, out);
        }
      } else {
        sensor_on_since_ = -1.0;
      }
    }
  }
  if (phase_ != MissionPhase::kIdle) {
    settle_observation(in);
  }
  if (phase_ == MissionPhase::kRunning && !handle_edges(in, out)) {
    if (stage_ == Stage::kWaitForReach) {
      wait_for_reach(in, out);
    } else {
      follow_plan(in, out);
    }
  }
  out.base.drive = phase_ == MissionPhase::kRunning;
  out.base.speed = out.base.drive ? config_.base_speed : 0.0;
  out.base.heading = config_.base_heading;
  previous_time_ = in.time;
  if (in.arm.valid) {
    previous_joints_ = in.arm.joints;
  }
}

bool FiducialSearchMission::handle_edges(const MissionInputs& in, MissionOutputs& out) {
  if (stage_ == Stage::kWaitForReach) {
    return false;  // the arm is holding after the previous fiducial: not a search
  }
  for (const SensorEdge& edge : in.edges) {
    if (edge.rising && edge.time >= records_[current_].approach_time &&
        intercept(edge.time, in, out)) {
      return true;
    }
  }
  return false;
}

JointVector FiducialSearchMission::joints_at(double edge_time, const MissionInputs& in) const {
  // The arm is sampled once per step: interpolate its joints to the edge's own timestamp.
  JointVector q = in.arm.joints;
  const double span = in.time - previous_time_;
  if (span > 0.0 && edge_time < in.time) {
    const double w = std::clamp((edge_time - previous_time_) / span, 0.0, 1.0);
    q = previous_joints_ + w * (in.arm.joints - previous_joints_);
  }
  return q;
}

Vec2 FiducialSearchMission::ground_point_at(double edge_time, const MissionInputs& in) const {
  return kinematics::beam_ground_point(
      kinematics::tool_pose_in_base(config_.arm, joints_at(edge_time, in)));
}

Vec2 FiducialSearchMission::tool_lean_at(double edge_time, const MissionInputs& in) const {
  const Vec3 axis =
      kinematics::tool_pose_in_base(config_.arm, joints_at(edge_time, in)).rotation.col(2);
  return axis.z() < -0.5 ? lean_of(axis) : Vec2(Vec2::Zero());
}

void FiducialSearchMission::update_filter(double t, const Vec2& z) {
  if (filter_.predict(t - filter_time_) == estimation::FilterStatus::kOk) {
    filter_time_ = t;
    static_cast<void>(filter_.update(z));  // a rejected update keeps the prediction
  }
}

void FiducialSearchMission::settle_observation(const MissionInputs& in) {
  if (!pending_.active) {
    return;
  }
  for (const SensorEdge& edge : in.edges) {
    if (!edge.rising && edge.time >= pending_.rising_time) {
      // The beam crossed the opening along a chord: its midpoint in time is where the beam was
      // nearest the tube's axis along the relative motion, so the entry bias cancels.
      const Vec2 ground_falling = ground_point_at(edge.time, in);
      const Vec2 mid = 0.5 * (pending_.rising_ground + ground_falling);
      settle_pending(0.5 * (pending_.rising_time + edge.time), mid);
      return;
    }
  }
  if (in.time - pending_.rising_time > config_.observation_timeout) {
    // No falling edge (the arm came to rest over the opening): the rising edge is all there is.
    settle_pending(pending_.rising_time, pending_.rising_ground);
  }
}

void FiducialSearchMission::settle_pending(double t, const Vec2& ground) {
  update_filter(t, pending_.fiducial - rotate(pending_.heading, ground));
  pending_.active = false;
  drop_plans_older_than_hit();
}

void FiducialSearchMission::wait_for_reach_again(double t, MissionOutputs& out) {
  // Out of reach ahead of the arm, on a line that crosses the reach as the base drives on: a
  // filter update (the last hit's observation settling) has moved the believed base back, or
  // the tube's line passes inside the arm's inner reach. It has not been missed: wait for it as
  // before its approach, and time its search from the new approach's arrival. The moves
  // already sent stand; a belief keeps what it has seen (its misses are still misses).
  FiducialRecord& record = records_[current_];
  record.state = FiducialState::kPending;
  record.arrival_time = -1.0;
  wait_with_no_plan();
  emit(out, EventKind::kWaitingForReach, t);
}

void FiducialSearchMission::wait_with_no_plan() {
  stage_ = Stage::kWaitForReach;
  waypoints_.clear();
  next_waypoint_ = 0;
  reached_waypoints_ = 0;
  observed_waypoints_ = 0;
  retry_after_ = 0.0;
  spiral_lean_index_ = 0;
  path_observed_ = false;
}

void FiducialSearchMission::drop_plans_older_than_hit() {
  // By now the mission has moved on (a hit ends its fiducial), and the falling edge often
  // comes only once the arm has left the opening for the next fiducial, whose approach, belief
  // and plan were then made from the filter before the hit: after a search that took long, its
  // prior a few centimetres wide where the hit has since narrowed it to millimetres. Start them
  // again from the filter with the hit: the belief (also one carried past a miss since the
  // hit) is dropped with the misses it was told, the moves already sent are kept (the arm is
  // on its way), the rest of the plan is made again.
  belief_active_ = false;
  spiral_lean_index_ = 0;
  if (stage_ == Stage::kWaitForReach) {
    return;  // nothing planned for the next one yet
  }
  // A failed plan leaves next_waypoint_ past an emptied plan.
  waypoints_.truncate(std::min(next_waypoint_, waypoints_.size()));
  retry_after_ = 0.0;
}

bool FiducialSearchMission::intercept(double edge_time, const MissionInputs& in,
                                      MissionOutputs& out) {
  const Vec2 ground = ground_point_at(edge_time, in);
  const double heading = believed_heading(in);
  const Vec2 tool_world = believed_base_position(edge_time, in) + rotate(heading, ground);
  if ((tool_world - config_.fiducials[current_]).norm() > config_.interception_gate) {
    emit(out, EventKind::kForeignReflector, edge_time, -1, 0, tool_world);
    return false;
  }

  FiducialRecord& record = records_[current_];
  record.state = FiducialState::kIntercepted;
  record.intercept_time = edge_time;
  record.search_time =
      record.arrival_time < 0.0 ? 0.0 : std::max(0.0, edge_time - record.arrival_time);
  record.position_error = (tool_world - config_.fiducials[current_]).norm();
  record.believed_tool_point = tool_world;

  if (uses_filter(config_.method)) {
    // DESIGN.md "Observation": the hit says where the base was, z = p_i - R(theta) g. The
    // rising edge comes as the beam enters the opening, up to its radius before the axis along
    // the motion; the observation waits for the falling edge (settle_observation).
    pending_.active = true;
    pending_.fiducial = config_.fiducials[current_];
    pending_.rising_time = edge_time;
    pending_.rising_ground = ground;
    pending_.heading = heading;
    if (!config_.observe_at_chord_midpoint) {
      update_filter(edge_time, pending_.fiducial - rotate(heading, ground));
      pending_.active = false;
    }
  }
  emit(out, EventKind::kIntercepted, edge_time, static_cast<int>(next_waypoint_), 0, tool_world);
  next_fiducial(edge_time, out);
  return true;
}

void FiducialSearchMission::miss(double t, MissionOutputs& out) {
  records_[current_].state = FiducialState::kMissed;
  emit(out, EventKind::kMissed, t);
  next_fiducial(t, out);
}

void FiducialSearchMission::next_fiducial(double t, MissionOutputs& out) {
  // After a hit the filter has moved on and the next belief starts from it. After a miss a
  // belief over position and lean still describes the same base error, and carries on
  // (carry_belief_past_miss); a tool-down belief starts afresh from the filter instead.
  const bool missed = records_[current_].state == FiducialState::kMissed;
  belief_active_ = belief_active_ && missed && tilt_belief_ != nullptr &&
                   config_.bayesian.carry_belief_past_miss;
  if (belief_active_ && current_ + 1 < records_.size()) {  // only a lean belief carries on
    // The next tube leans on its own.
    belief_active_ =
        tilt_belief_->respread_lean(lean_prior(current_ + 1)) == search::SearchStatus::kOk;
  }
  ++current_;
  wait_with_no_plan();
  approach_failure_told_ = false;
  if (current_ >= records_.size()) {
    stop(MissionPhase::kFinished, EventKind::kRunFinished, t, out);
  }
}

void FiducialSearchMission::wait_for_reach(const MissionInputs& in, MissionOutputs& out) {
  const double t = in.time;
  if (!in.arm.valid || t < retry_after_) {
    return;
  }
  if (in_reach(current_, t, in)) {
    const search::SearchStatus status = plan_approach(in);
    if (status == search::SearchStatus::kOk) {
      FiducialRecord& record = records_[current_];
      record.state = FiducialState::kApproaching;
      record.approach_time = t;
      stage_ = Stage::kApproach;
      emit(out, EventKind::kApproach, t);
      follow_plan(in, out);
    } else {
      if (!approach_failure_told_) {  // why this fiducial gets no search, said once
        emit(out, EventKind::kPlanFailed, t, -1, static_cast<int>(status));
        approach_failure_told_ = true;
      }
      retry_after_ = t + kReplanBackoff;
    }
  } else if (passed(current_, t, in)) {
    miss(t, out);
  }
}

search::SearchStatus FiducialSearchMission::plan_approach(const MissionInputs& in) {
  const double t = in.time;
  planner_.set_start(in.arm.joints);
  const Vec2 point = fiducial_in_base(current_, t, in);
  const auto retime_and_load = [&](const auto& points, auto& plan) {
    const search::SearchStatus status =
        search::retime(points, base_velocity_in_base(in), planner_, config_.retiming, plan);
    if (status == search::SearchStatus::kOk) {
      load_waypoints(plan, points, t, believed_base_position(t, in), in);
    }
    return status;
  };
  search::SearchStatus status = search::SearchStatus::kOk;
  if (tilts_tool() && surveyed(current_)) {
    // A surveyed tube: meet it leaning with it, where its whole opening is in view.
    approach_aim_.clear();
    static_cast<void>(approach_aim_.push_back(
        ToolAim{point, rotate(-believed_heading(in), lean_prior(current_).mean)}));
    status = retime_and_load(approach_aim_, approach_aim_plan_);
  } else {
    approach_point_.clear();
    static_cast<void>(approach_point_.push_back(point));
    status = retime_and_load(approach_point_, approach_plan_);
  }
  if (status != search::SearchStatus::kOk) {
    return status;
  }
  if (uses_belief() && !belief_active_ && !start_belief(in)) {
    waypoints_.clear();
    return search::SearchStatus::kNotFinite;  // start_belief: no finite prior to search with
  }
  return waypoints_.empty() ? search::SearchStatus::kNoReachablePoint : search::SearchStatus::kOk;
}

search::SearchStatus FiducialSearchMission::plan_search(const MissionInputs& in) {
  const double t = in.time;
  planner_.set_start(in.arm.joints);
  if (config_.method == SearchMethod::kStochastic) {
    estimation::ConstantVelocityFilter predicted = filter_;
    if (predicted.predict(t - filter_time_) != estimation::FilterStatus::kOk) {
      return search::SearchStatus::kNotFinite;
    }
    estimation::PositionMarginal marginal = predicted.position_marginal();
    if (config_.sampling == SamplingCovariance::kPosterior) {
      marginal.covariance = filter_.position_marginal().covariance;  // eq. 6: Sigma(t|t)
    }
    search::StochasticSearchRequest request;
    request.base_mean = marginal.mean;
    request.base_covariance = marginal.covariance;
    request.base_heading = believed_heading(in);
    request.fiducial = config_.fiducials[current_];
    request.base_velocity = base_velocity_in_base(in);
    search::StochasticSearchParams params;
    params.sample_count = config_.sample_count;
    params.grid_pitch = config_.grid_pitch;
    params.retiming = config_.retiming;
    const search::SearchStatus status =
        search::plan_stochastic_search(request, params, rng_, planner_, stochastic_plan_);
    if (status == search::SearchStatus::kOk) {
      cell_shares_.clear();
      for (const search::GridCell& cell : stochastic_plan_.cells) {
        static_cast<void>(cell_shares_.push_back(static_cast<double>(cell.count) /
                                                 static_cast<double>(config_.sample_count)));
      }
      load_waypoints(stochastic_plan_.retimed, stochastic_plan_.search_points, t, marginal.mean, in,
                     &cell_shares_);
      last_plan_convergence_ = stochastic_plan_.retimed.iteration_rmse;
    }
    return status;
  }
  if (config_.method == SearchMethod::kBayesian) {
    return plan_bayesian(in);
  }
  if (config_.method == SearchMethod::kBayesian6dof) {
    return plan_bayesian_tilt(in);
  }
  if (config_.method == SearchMethod::kSpiral6dof) {
    return plan_spiral_tilt(in);
  }
  const search::SearchStatus status =
      search::plan_spiral_search(fiducial_in_base(current_, t, in), base_velocity_in_base(in),
                                 config_.spiral, config_.retiming, planner_, spiral_plan_);
  if (status == search::SearchStatus::kOk) {
    load_waypoints(spiral_plan_.retimed, spiral_plan_.search_points, t,
                   believed_base_position(t, in), in);
    last_plan_convergence_ = spiral_plan_.retimed.iteration_rmse;
  }
  return status;
}

template <std::size_t N, typename Point>
void FiducialSearchMission::load_waypoints(const search::RetimedPlan<N, Point>& retimed,
                                           const FixedVector<Point, N>& planned, double t0,
                                           const Vec2& base_at_t0, const MissionInputs& in,
                                           const FixedVector<double, N>* probability,
                                           const FixedVector<Vec2, N>* hypothesis) {
  waypoints_.clear();
  next_waypoint_ = 0;
  reached_waypoints_ = 0;
  observed_waypoints_ = 0;
  const double heading = believed_heading(in);
  // Replay the planner over the final points: the same warm-started IK chain the last retiming
  // pass timed, now keeping each configuration and the synchronised move into it.
  planner_.begin();
  for (std::size_t k = 0; k < retimed.points.size(); ++k) {
    const MoveTime move = planner_.next(retimed.points[k]);
    if (!move.reachable) {
      continue;  // cannot happen for points the last pass kept; skip rather than guess
    }
    Waypoint w;
    w.target_base = ground_of(retimed.points[k]);
    w.lean = lean_of_point(retimed.points[k]);
    w.planned_base = ground_of(planned[retimed.source_index[k]]);
    w.planned_world = base_at_t0 + rotate(heading, w.planned_base);
    w.joints = planner_.joints();
    w.speed = planner_.last_move().cruise_speed().cwiseMax(kMinJointSpeed);
    w.start = t0 + (k == 0 ? 0.0 : retimed.arrival_times[k - 1]);
    w.arrive = w.start + planner_.last_move().duration();
    w.settled = t0 + retimed.arrival_times[k];
    const std::size_t source = retimed.source_index[k];
    if (probability != nullptr && source < probability->size()) {
      w.probability = (*probability)[source];
    }
    if (hypothesis != nullptr && source < hypothesis->size()) {
      w.hypothesis = (*hypothesis)[source];
    }
    if (!waypoints_.push_back(w)) {
      break;  // same capacity as the plan: cannot overflow
    }
  }
}

void FiducialSearchMission::follow_plan(const MissionInputs& in, MissionOutputs& out) {
  const double t = in.time;
  FiducialRecord& record = records_[current_];
  while (next_waypoint_ < waypoints_.size() && t >= waypoints_[next_waypoint_].start) {
    const Waypoint& w = waypoints_[next_waypoint_];
    out.arm.send = true;
    out.arm.goal = w.joints;
    out.arm.speed = w.speed;
    ++next_waypoint_;
  }
  while (reached_waypoints_ < next_waypoint_ && t >= waypoints_[reached_waypoints_].arrive) {
    const Waypoint& w = waypoints_[reached_waypoints_];
    if (stage_ == Stage::kApproach) {
      record.arrival_time = w.arrive;
    } else {
      ++record.points_tried;
      emit(out, EventKind::kPointReached, w.arrive, static_cast<int>(reached_waypoints_), 0,
           w.planned_world);
    }
    ++reached_waypoints_;
  }
  if (!in_reach(current_, t, in)) {
    if (ahead_of_reach(current_, t, in)) {
      wait_for_reach_again(t, out);
    } else {
      miss(t, out);
    }
    return;
  }
  if (belief_active_) {
    observe_misses(in);
  }
  const bool plan_done = waypoints_.empty() || t >= waypoints_.back().settled;
  if (!plan_done || t < retry_after_) {
    return;
  }
  const bool first = stage_ == Stage::kApproach;
  const search::SearchStatus status = plan_search(in);
  if (status != search::SearchStatus::kOk) {
    emit(out, EventKind::kPlanFailed, t, -1, static_cast<int>(status));
    waypoints_.clear();
    retry_after_ = t + kReplanBackoff;
    return;
  }
  stage_ = Stage::kSearch;
  record.state = FiducialState::kSearching;
  ++record.plans;
  if (waypoints_.empty() || t >= waypoints_.back().settled) {
    // Over as soon as made (every point already where the tool is): it backs off as a failed
    // plan does, so neither the call below nor the next cycles plan again at once.
    retry_after_ = t + kReplanBackoff;
  }
  emit(out, first ? EventKind::kSearchStarted : EventKind::kReplanned, t,
       static_cast<int>(waypoints_.size()));
  follow_plan(in, out);
}

bool FiducialSearchMission::surveyed(std::size_t fiducial) const {
  return fiducial < config_.tilt.tube_leans.size();  // none, or one per fiducial (check_config)
}

search::LeanPrior FiducialSearchMission::lean_prior(std::size_t fiducial) const {
  search::LeanPrior prior = config_.tilt.lean;
  if (surveyed(fiducial)) {
    prior.mean = config_.tilt.tube_leans[fiducial];
  }
  return prior;
}

bool FiducialSearchMission::start_belief(const MissionInputs& in) {
  // The prior: the filter's prediction to now (eq. 3), mean and covariance, as a belief over
  // the base's position error about the predicted mean.
  estimation::ConstantVelocityFilter predicted = filter_;
  if (predicted.predict(in.time - filter_time_) != estimation::FilterStatus::kOk) {
    return false;
  }
  const double aim = config_.bayesian.aim_sigma;
  const Mat2 prior = predicted.position_marginal().covariance + aim * aim * Mat2::Identity();
  if (tilt_belief_) {
    belief_active_ = tilt_belief_->reset(prior, believed_heading(in), config_.bayesian.grid,
                                         lean_prior(current_)) == search::SearchStatus::kOk;
  } else {
    belief_active_ = belief_.reset(prior, believed_heading(in), config_.bayesian.grid) ==
                     search::SearchStatus::kOk;
  }
  belief_time_ = in.time;
  return belief_active_;
}

search::ErrorGrowth FiducialSearchMission::error_growth() const {
  // The filter's covariance at its last update, split into position and velocity blocks; the
  // aim error is a constant offset, so it counts with the position.
  const estimation::Mat4& p = filter_.covariance();
  const int ip[2] = {estimation::StateIndex::kX, estimation::StateIndex::kY};
  search::ErrorGrowth growth;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      growth.pp(i, j) = p(ip[i], ip[j]);
      growth.pv(i, j) = p(ip[i], ip[j] + 1);
      growth.vv(i, j) = p(ip[i] + 1, ip[j] + 1);
    }
  }
  const double aim = config_.bayesian.aim_sigma;
  growth.pp += aim * aim * Mat2::Identity();
  growth.belief_tau = belief_time_ - filter_time_;
  return growth;
}

void FiducialSearchMission::observe_misses(const MissionInputs& in) {
  const double t = in.time;
  const search::BayesianSearchParams& p = config_.bayesian.search;
  const search::ErrorGrowth growth = error_growth();
  const bool along_path = config_.bayesian.path_observation_spacing > 0.0;
  bool observed =
      along_path && stage_ == Stage::kSearch && in.arm.valid && observe_path(in, growth);
  while (observed_waypoints_ < waypoints_.size() && observed_waypoints_ < next_waypoint_ &&
         t >= waypoints_[observed_waypoints_].settled) {
    if (along_path && !tilt_belief_) {
      ++observed_waypoints_;  // its aim is on the path, observed there
      continue;
    }
    // With a lean belief the settled point is observed too: the wrist may have turned there
    // after the path's last observation.
    // The point settled without a hit (a hit ends the search first). Tell the belief where the
    // beam really was: the tool's ground point from the measured joints, not the plan's target.
    const Vec2 aim =
        believed_base_position(t, in) + rotate(believed_heading(in), ground_point_at(t, in));
    if (tilt_belief_) {
      const Vec2 lean = rotate(believed_heading(in), tool_lean_at(t, in));
      static_cast<void>(tilt_belief_->observe_miss(
          tilt_belief_->disc_map(growth.map(t - filter_time_)), config_.fiducials[current_] - aim,
          lean, p.detection_radius, p.detection_probability));
    } else {
      static_cast<void>(belief_.observe_miss(growth.map(t - filter_time_),
                                             config_.fiducials[current_] - aim, p.detection_radius,
                                             p.detection_probability));
    }
    ++observed_waypoints_;
    observed = true;
  }
  if (!observed || stage_ != Stage::kSearch || next_waypoint_ >= waypoints_.size()) {
    return;
  }
  const Waypoint& next = waypoints_[next_waypoint_];
  const Mat2 g = growth.map(next.settled - filter_time_);
  const double mass =
      tilt_belief_ ? tilt_belief_->detection_mass(tilt_belief_->disc_map(g), g * next.hypothesis,
                                                  rotate(believed_heading(in), next.lean),
                                                  p.detection_radius)
                   : belief_.disc_mass(g, g * next.hypothesis, p.detection_radius);
  const double now = p.detection_probability * mass;
  if (now < config_.bayesian.replan_ratio * next.probability) {
    // The belief has moved away from the plan: end it with the moves already started.
    waypoints_.truncate(next_waypoint_);
  }
}

bool FiducialSearchMission::observe_path(const MissionInputs& in,
                                         const search::ErrorGrowth& growth) {
  // The tool's aim now, from the measured joints; a miss there once it has moved far enough
  // from the last one observed (BayesianConfig::path_observation_spacing).
  const double t = in.time;
  const search::BayesianSearchParams& p = config_.bayesian.search;
  const Vec2 aim =
      believed_base_position(t, in) + rotate(believed_heading(in), ground_point_at(t, in));
  const double spacing = config_.bayesian.path_observation_spacing * p.detection_radius;
  if (path_observed_ && (aim - last_path_aim_).norm() < spacing) {
    return false;
  }
  const bool first = !path_observed_;
  path_observed_ = true;
  last_path_aim_ = aim;
  if (first) {
    return false;  // the plan's first point is observed when the tool has left it
  }
  const Mat2 g = growth.map(t - filter_time_);
  if (tilt_belief_) {
    // The beam's lean now, measured like its aim: the lens it tests (tilt_belief.hpp).
    const Vec2 lean = rotate(believed_heading(in), tool_lean_at(t, in));
    static_cast<void>(tilt_belief_->observe_miss(tilt_belief_->disc_map(g),
                                                 config_.fiducials[current_] - aim, lean,
                                                 p.detection_radius, p.detection_probability));
  } else {
    static_cast<void>(belief_.observe_miss(g, config_.fiducials[current_] - aim, p.detection_radius,
                                           p.detection_probability));
  }
  return true;
}

search::BayesianSearchRequest FiducialSearchMission::bayesian_request(
    const MissionInputs& in) const {
  const double t = in.time;
  search::BayesianSearchRequest request;
  request.base_mean = believed_base_position(t, in);
  request.base_heading = believed_heading(in);
  request.fiducial = config_.fiducials[current_];
  request.base_velocity = base_velocity_in_base(in);
  request.tool_ground = ground_point_at(t, in);
  request.growth = error_growth();
  request.tau = t - filter_time_;
  return request;
}

search::SearchStatus FiducialSearchMission::plan_bayesian(const MissionInputs& in) {
  const double t = in.time;
  if (!belief_active_ && !start_belief(in)) {
    return search::SearchStatus::kCovarianceNotPositive;
  }
  observe_misses(in);
  const search::BayesianSearchRequest request = bayesian_request(in);
  search::BayesianSearchParams params = config_.bayesian.search;
  params.retiming = config_.retiming;
  const search::SearchStatus status =
      search::plan_bayesian_search(request, params, belief_, planner_, bayesian_plan_);
  if (status == search::SearchStatus::kOk) {
    load_waypoints(bayesian_plan_.retimed, bayesian_plan_.search_points, t, request.base_mean, in,
                   &bayesian_plan_.point_probability, &bayesian_plan_.point_errors);
    last_plan_convergence_ = bayesian_plan_.retimed.iteration_rmse;
  }
  return status;
}

search::SearchStatus FiducialSearchMission::plan_bayesian_tilt(const MissionInputs& in) {
  const double t = in.time;
  if (!belief_active_ && !start_belief(in)) {
    return search::SearchStatus::kCovarianceNotPositive;
  }
  observe_misses(in);
  search::BayesianTiltSearchRequest request;
  request.position = bayesian_request(in);
  const search::BayesianSearchRequest& at = request.position;
  request.tool_lean = tool_lean_at(t, in);
  search::BayesianTiltSearchParams params;
  params.position = config_.bayesian.search;
  params.position.retiming = config_.retiming;
  params.position.growth_refresh = config_.tilt.growth_refresh;
  params.lean_step = config_.tilt.lean_step;
  params.lean_rings = config_.tilt.lean_rings;
  params.tool_height = config_.planner.search_height;
  params.wrist_speed = config_.arm.max_speed.minCoeff();
  params.wrist_acceleration = config_.arm.max_accel.minCoeff();
  TiltPlanType& plan = *tilt_plan_;
  const search::SearchStatus status =
      search::plan_bayesian_tilt_search(request, params, *tilt_belief_, planner_, plan);
  if (status == search::SearchStatus::kOk) {
    load_waypoints(plan.retimed, plan.search_points, t, at.base_mean, in, &plan.point_probability,
                   &plan.point_errors);
    last_plan_convergence_ = plan.retimed.iteration_rmse;
  }
  return status;
}

search::SearchStatus FiducialSearchMission::plan_spiral_tilt(const MissionInputs& in) {
  // eq. 1 about the filter's expected fiducial position, at the tube's prior lean (lean.mean
  // unless surveyed), then +-a from it along the track, then +-a across it (W), one plan each,
  // round again.
  const double t = in.time;
  const double a = config_.tilt.spiral_lean;
  const Vec2 leans[] = {Vec2::Zero(), Vec2(a, 0.0), Vec2(-a, 0.0), Vec2(0.0, a), Vec2(0.0, -a)};
  const std::size_t count = std::size(leans);
  const double heading = believed_heading(in);
  const Vec2 lean = rotate(-heading, lean_prior(current_).mean +
                                         rotate(config_.base_heading, leans[spiral_lean_index_]));
  spiral_lean_index_ = (spiral_lean_index_ + 1) % count;
  search::SearchStatus status =
      search::spiral_points(fiducial_in_base(current_, t, in), config_.spiral, spiral_points_);
  if (status != search::SearchStatus::kOk) {
    return status;
  }
  spiral_aims_.clear();
  for (const Vec2& p : spiral_points_) {
    static_cast<void>(spiral_aims_.push_back(ToolAim{p, lean}));
  }
  status = search::retime(spiral_aims_, base_velocity_in_base(in), planner_, config_.retiming,
                          spiral_aim_plan_);
  if (status == search::SearchStatus::kOk) {
    load_waypoints(spiral_aim_plan_, spiral_aims_, t, believed_base_position(t, in), in);
    last_plan_convergence_ = spiral_aim_plan_.iteration_rmse;
  }
  return status;
}

const char* to_string(MissionPhase phase) {
  switch (phase) {
    case MissionPhase::kIdle:
      return "idle";
    case MissionPhase::kRunning:
      return "running";
    case MissionPhase::kFinished:
      return "finished";
    case MissionPhase::kAborted:
      return "aborted";
    case MissionPhase::kFaulted:
      return "faulted";
  }
  return "?";
}

}  // namespace fidseek::mission
