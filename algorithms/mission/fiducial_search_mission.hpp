#pragma once
// Algorithm 1 of the paper as a time-stepped state machine: the code the firmware runs on the
// robot and the simulator runs on the host.
//
//   FiducialSearchMission mission(config);      // start-up: computes the reach, may throw
//   loop: mission.step(inputs, outputs);        // no heap; inputs/outputs per mission_io.hpp
//
// Per fiducial i, in order (alg. 1):
//   pending      the base drives; once p_i is in reach (kinematic reach about the arm's mount
//                axis, reach.hpp) the arm moves to its expected position: a one-point plan,
//                compensated for the base's motion and retimed like any search (alg. 2).
//   approaching  a rising sensor edge means intercepted with t_i = 0. Once the arm has
//                arrived and settled without a hit, a search is planned.
//   searching    stochastic: the filter predicted to now, 256 samples of the base position
//                (eq. 6), discretised and ordered (sec. 2.1.3); spiral: eq. 1 about the
//                dead-reckoned expected position; spiral-filter: eq. 1 about the bayesian
//                filter's prediction; bayesian: a belief over the base's position error,
//                initialised from the filter's prediction when the approach is planned, told
//                of every settled point that did not fire (the approach point first) at the
//                tool's measured aim, points by detection probability per move time
//                (bayesian_search.hpp), re-planned when the next point's probability has
//                fallen below replan_ratio of what the plan expected. All compensated and
//                retimed (eq. 7, alg. 2)
//                and executed point by point on the plan's timeline. A rising edge at any time
//                in the motion is an interception (detection along the continuous motion). A
//                plan used up while p_i is still in reach is replaced by a new one.
//   intercepted  e_i and t_i recorded; filter methods: the filter is updated with the base position
//                the hit implies, z = p_i - R(theta) g, g the tool's ground point in B from the
//                arm's joints at the edge time (DESIGN.md "Observation").
//   missed       p_i was passed (left the reach behind the arm), or left it where it cannot
//                come back, without a hit. A tube out of reach ahead of the arm on a line that
//                will cross the reach (a filter update put it back there, or the line passes
//                inside the inner reach) is waited for again, not missed (kWaitingForReach,
//                then a second kApproach when it comes into reach).
// After the last fiducial the base stops. An abort request stops the base and holds the arm; a
// sensor on for longer than sensor_stuck_after is a fault that does the same.
//
// "What the robot believes" of its base at time t: the filter methods (stochastic, bayesian,
// spiral-filter), the filter's constant-velocity prediction; spiral, odometry (the
// deterministic baseline uses no filter).

#include <cstddef>
#include <memory>
#include <optional>

#include "algorithms/common/fixed_vector.hpp"
#include "algorithms/common/random.hpp"
#include "algorithms/estimation/constant_velocity_filter.hpp"
#include "algorithms/kinematics/kinematic_motion_planner.hpp"
#include "algorithms/kinematics/reach.hpp"
#include "algorithms/mission/fiducial_record.hpp"
#include "algorithms/mission/mission_config.hpp"
#include "algorithms/mission/mission_io.hpp"
#include "algorithms/search/search_plan.hpp"

namespace fidseek::mission {

enum class MissionPhase : std::uint8_t {
  kIdle,      // before the first step
  kRunning,   // driving, approaching or searching
  kFinished,  // every fiducial intercepted or missed
  kAborted,   // operator abort
  kFaulted,   // the mission stopped itself (sensor stuck)
};

const char* to_string(MissionPhase phase);

inline constexpr std::size_t kMaxPlanPoints = search::kDefaultSampleCapacity;

// One arm move of the plan being executed, on the mission clock.
struct Waypoint {
  Vec2 target_base = Vec2::Zero();    // compensated ground point, B at arrival
  Vec2 planned_base = Vec2::Zero();   // the uncompensated search point s_k, B at the plan's t0
  Vec2 planned_world = Vec2::Zero();  // the same point in W (what is searched)
  JointVector joints = JointVector::Zero();
  JointVector speed = JointVector::Zero();
  double start = 0.0;    // move starts
  double arrive = 0.0;   // move ends
  double settled = 0.0;  // settle time over: the next move may start
  // What the plan expected of the point: its detection probability (bayesian: given the misses
  // before it; stochastic: the cell's share of the samples; 0 for the spiral) and, bayesian,
  // the base-error hypothesis e it tests (W).
  double probability = 0.0;
  Vec2 hypothesis = Vec2::Zero();
  // The tool's lean (tool_aim.hpp), B: 0 for the tool-down methods.
  Vec2 lean = Vec2::Zero();
};

class FiducialSearchMission {
 public:
  // Computes the reach from the kinematics (a few thousand IK solves). Throws
  // std::invalid_argument naming what is wrong with the configuration.
  explicit FiducialSearchMission(const MissionConfig& config);
  // Same with a reach computed beforehand for this arm (sweeps share one).
  FiducialSearchMission(const MissionConfig& config, const kinematics::ReachLimits& reach);

  void step(const MissionInputs& inputs, MissionOutputs& outputs);

  [[nodiscard]] MissionPhase phase() const { return phase_; }
  [[nodiscard]] bool done() const {
    return phase_ != MissionPhase::kIdle && phase_ != MissionPhase::kRunning;
  }
  [[nodiscard]] std::size_t current_fiducial() const { return current_; }
  [[nodiscard]] const FixedVector<FiducialRecord, kMaxFiducials>& records() const {
    return records_;
  }
  [[nodiscard]] std::size_t intercepted_count() const;
  [[nodiscard]] const kinematics::ReachLimits& reach() const { return reach_; }
  [[nodiscard]] const MissionConfig& config() const { return config_; }
  // The plan being executed (approach or search), and how many of its moves have started.
  [[nodiscard]] const FixedVector<Waypoint, kMaxPlanPoints>& plan() const { return waypoints_; }
  [[nodiscard]] std::size_t plan_progress() const { return next_waypoint_; }
  // The believed base position in W at time t (see the top of this file).
  [[nodiscard]] Vec2 believed_base_position(double t, const MissionInputs& in) const;
  [[nodiscard]] double believed_heading(const MissionInputs& in) const;
  // The bayesian methods' belief as a base position (W) at time t, for reports: the believed
  // base plus G(t) m_e, covariance G Sigma_e G^T, with m_e and Sigma_e the belief's moments after
  // the misses it was told (G: ErrorGrowth::map). It is the belief as the planner maps it: the
  // part of the predicted error G's linear map leaves out (P(tau) - C P(tau_b)^-1 C^T, a few
  // per cent of the variance seconds after the belief started) is not in it. Nothing while no
  // belief is active.
  [[nodiscard]] std::optional<estimation::PositionMarginal> belief_base_moments(
      double t, const MissionInputs& in) const;
  [[nodiscard]] const estimation::ConstantVelocityFilter& filter() const { return filter_; }
  [[nodiscard]] double filter_time() const { return filter_time_; }  // its last update (s)
  // The bayesian belief over the base's position error for the current fiducial.
  [[nodiscard]] const search::BeliefGrid<search::kBayesianGridSide>& belief() const {
    return belief_;
  }
  // bayesian-6dof's belief over position error and lean (null for the other methods).
  using TiltBeliefType = search::TiltBelief<search::kTiltGridSide, search::kTiltLeanSide>;
  [[nodiscard]] const TiltBeliefType* tilt_belief() const { return tilt_belief_.get(); }
  // RMSE between consecutive retiming iterations of the last search plan (paper fig. 3(c)).
  [[nodiscard]] const FixedVector<double, search::kMaxRetimingIterations>& last_plan_convergence()
      const {
    return last_plan_convergence_;
  }

 private:
  enum class Stage : std::uint8_t { kWaitForReach, kApproach, kSearch };

  void start(const MissionInputs& in, MissionOutputs& out);
  void stop(MissionPhase phase, EventKind why, double t, MissionOutputs& out);
  void emit(MissionOutputs& out, EventKind kind, double t, int point = -1, int code = 0,
            const Vec2& position = Vec2::Zero());
  [[nodiscard]] bool handle_edges(const MissionInputs& in, MissionOutputs& out);
  // False when the edge is outside the interception gate (another fiducial's reflector).
  [[nodiscard]] bool intercept(double edge_time, const MissionInputs& in, MissionOutputs& out);
  [[nodiscard]] JointVector joints_at(double edge_time, const MissionInputs& in) const;
  [[nodiscard]] Vec2 ground_point_at(double edge_time, const MissionInputs& in) const;
  // The tool's lean (B) from the measured joints.
  [[nodiscard]] Vec2 tool_lean_at(double edge_time, const MissionInputs& in) const;
  void update_filter(double t, const Vec2& z);
  void settle_observation(const MissionInputs& in);
  // The hit's observation has reached the filter: whatever the next fiducial planned before it
  // (and the belief it started) came from the filter without that hit.
  void drop_plans_older_than_hit();
  void settle_pending(double t, const Vec2& ground);  // the filter takes the hit at t, ground (B)
  // Out of reach ahead of the arm: not a miss (kWaitingForReach).
  void wait_for_reach_again(double t, MissionOutputs& out);
  void wait_with_no_plan();  // the current fiducial's plan cleared, waiting for its reach
  void wait_for_reach(const MissionInputs& in, MissionOutputs& out);
  void follow_plan(const MissionInputs& in, MissionOutputs& out);
  void miss(double t, MissionOutputs& out);
  void next_fiducial(double t, MissionOutputs& out);

  [[nodiscard]] Vec2 fiducial_in_base(std::size_t i, double t, const MissionInputs& in) const;
  [[nodiscard]] bool in_reach(std::size_t i, double t, const MissionInputs& in) const;
  // How far ahead of the mount axis along the drive a point of B is (m; < 0 behind it).
  [[nodiscard]] double along_drive(const Vec2& point_base) const;
  [[nodiscard]] bool passed(std::size_t i, double t, const MissionInputs& in) const;
  // Out of reach ahead of the arm, on a line that crosses the reach as the base drives on.
  [[nodiscard]] bool ahead_of_reach(std::size_t i, double t, const MissionInputs& in) const;
  [[nodiscard]] Vec2 base_velocity_in_base(const MissionInputs& in) const;
  [[nodiscard]] search::SearchStatus plan_approach(const MissionInputs& in);
  [[nodiscard]] search::SearchStatus plan_search(const MissionInputs& in);
  // Both bayesian plans' request: the believed base, the fiducial, the aim and the growth now.
  [[nodiscard]] search::BayesianSearchRequest bayesian_request(const MissionInputs& in) const;
  [[nodiscard]] search::SearchStatus plan_bayesian(const MissionInputs& in);
  [[nodiscard]] search::SearchStatus plan_bayesian_tilt(const MissionInputs& in);
  [[nodiscard]] search::SearchStatus plan_spiral_tilt(const MissionInputs& in);
  [[nodiscard]] bool uses_belief() const;
  [[nodiscard]] bool tilts_tool() const;  // the 6DOF methods
  [[nodiscard]] bool start_belief(const MissionInputs& in);
  [[nodiscard]] bool surveyed(std::size_t fiducial) const;  // its tube's lean was measured
  // Fiducial i's lean prior: the configured one, about its surveyed lean if it has one.
  [[nodiscard]] search::LeanPrior lean_prior(std::size_t fiducial) const;
  [[nodiscard]] search::ErrorGrowth error_growth() const;
  // A miss along the tool's path (BayesianConfig::path_observation_spacing) through the
  // error's growth observe_misses already holds; true if observed.
  [[nodiscard]] bool observe_path(const MissionInputs& in, const search::ErrorGrowth& growth);
  void observe_misses(const MissionInputs& in);
  template <std::size_t N, typename Point>
  void load_waypoints(const search::RetimedPlan<N, Point>& retimed,
                      const FixedVector<Point, N>& planned, double t0, const Vec2& base_at_t0,
                      const MissionInputs& in, const FixedVector<double, N>* probability = nullptr,
                      const FixedVector<Vec2, N>* hypothesis = nullptr);

  MissionConfig config_;
  kinematics::ReachLimits reach_;
  kinematics::KinematicMotionPlanner planner_;
  estimation::ConstantVelocityFilter filter_;
  double filter_time_ = 0.0;
  double start_time_ = 0.0;
  Xoshiro256StarStar rng_;

  MissionPhase phase_ = MissionPhase::kIdle;
  Stage stage_ = Stage::kWaitForReach;
  std::size_t current_ = 0;
  FixedVector<FiducialRecord, kMaxFiducials> records_;

  search::StochasticPlan<kMaxPlanPoints> stochastic_plan_;
  search::SpiralPlan<search::kDefaultSpiralCapacity> spiral_plan_;
  search::BayesianPlan<search::kBayesianGridSide, search::kBayesianPointCapacity> bayesian_plan_;
  search::BeliefGrid<search::kBayesianGridSide> belief_;
  // bayesian-6dof (~9 MB together): allocated once, at construction, for that method only.
  using TiltPlanType = search::BayesianTiltPlan<search::kTiltGridSide, search::kTiltLeanSide,
                                                search::kBayesianPointCapacity>;
  std::unique_ptr<TiltBeliefType> tilt_belief_;
  std::unique_ptr<TiltPlanType> tilt_plan_;
  // spiral-6dof: the spiral's points at the present lean, and which lean comes next.
  FixedVector<Vec2, search::kDefaultSpiralCapacity> spiral_points_;
  FixedVector<ToolAim, search::kDefaultSpiralCapacity> spiral_aims_;
  search::RetimedPlan<search::kDefaultSpiralCapacity, ToolAim> spiral_aim_plan_;
  std::size_t spiral_lean_index_ = 0;
  bool belief_active_ = false;
  double belief_time_ = 0.0;            // when the belief was started (its errors are at that time)
  std::size_t observed_waypoints_ = 0;  // settled waypoints told to the belief
  bool path_observed_ = false;          // the tool's path has an observed aim this fiducial
  Vec2 last_path_aim_ = Vec2::Zero();   // W, the last aim observed along the path
  FixedVector<double, kMaxPlanPoints> cell_shares_;  // stochastic: cell count / n_s
  FixedVector<Vec2, 1> approach_point_;
  search::RetimedPlan<1> approach_plan_;
  // The 6DOF methods' approach to a surveyed tube: the tool leaning with it.
  FixedVector<ToolAim, 1> approach_aim_;
  search::RetimedPlan<1, ToolAim> approach_aim_plan_;
  FixedVector<Waypoint, kMaxPlanPoints> waypoints_;
  std::size_t next_waypoint_ = 0;
  std::size_t reached_waypoints_ = 0;
  FixedVector<double, search::kMaxRetimingIterations> last_plan_convergence_;
  double retry_after_ = 0.0;
  // The approach to the current fiducial could not be planned and a kPlanFailed said why (once
  // per fiducial: it is retried every kReplanBackoff until the fiducial leaves reach).
  bool approach_failure_told_ = false;

  // An interception's filter observation, waiting for the falling edge (stochastic method).
  struct PendingObservation {
    bool active = false;
    Vec2 fiducial = Vec2::Zero();
    double rising_time = 0.0;
    Vec2 rising_ground = Vec2::Zero();  // tool ground point in B at the rising edge
    double heading = 0.0;
  };
  PendingObservation pending_;

  double sensor_on_since_ = -1.0;
  double previous_time_ = 0.0;
  JointVector previous_joints_ = JointVector::Zero();
};

}  // namespace fidseek::mission
