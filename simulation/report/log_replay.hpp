#pragma once
// A logged run through the unchanged mission code (DESIGN.md "One seam for the mission"): the
// MissionConfig is rebuilt from the run folder's config.toml with the header's command-line
// values (method, speed, heading, seed, start heading), a FiducialSearchMission is stepped with
// every logged input in order, and what the log does not hold is read off it: every plan with
// its planned and compensated points, and what the robot believed of its base (the filter's
// mean and covariance) at each plan and each cycle. The replay's events are compared with the
// logged E lines, so a report says whether the decisions it draws are the ones the robot made.

#include <string>
#include <vector>

#include "algorithms/mission/fiducial_record.hpp"
#include "algorithms/mission/mission_config.hpp"
#include "simulation/report/run_log_reader.hpp"

namespace fidseek::sim {

struct ReplayedPoint {
  Vec2 planned_world = Vec2::Zero();      // s_k in W (what is searched)
  Vec2 compensated_world = Vec2::Zero();  // eq. 7's s_hat_k, drawn in W from the base at t0
  double arrive = 0.0;                    // planned arrival, mission clock (s)
  double settled = 0.0;                   // T_k of eq. 7: arrival plus settle time (s)
  bool started = false;                   // the arm was sent there (the move began)
  bool reached = false;                   // the mission reported it reached (point_reached)
};

enum class PlanKind { kApproach, kSearch, kReplan };
const char* to_string(PlanKind kind);

struct ReplayedPlan {
  PlanKind kind = PlanKind::kSearch;
  double time = 0.0;  // mission clock (s)
  int fiducial = -1;
  // What the robot believed of its base when it planned: stochastic, the filter's mean
  // predicted to `time` and the position covariance eq. 6 sampled; the bayesian methods, their
  // belief's mean and covariance after the misses told to it (not a Gaussian: its moments);
  // the spirals, odometry or the filter's mean (no covariance: the spiral samples nothing).
  Vec2 belief_mean = Vec2::Zero();
  // belief_mean less the filter's (or odometry's) believed base: G m_e for the bayesian methods,
  // where the misses have moved the belief's mean; zero for the others.
  Vec2 belief_offset = Vec2::Zero();
  bool has_covariance = false;
  Mat2 belief_covariance = Mat2::Zero();
  std::vector<ReplayedPoint> points;
};

struct ReplayedCycle {
  double time = 0.0;
  Vec2 belief = Vec2::Zero();  // believed base position in W after the step
};

struct ReplayResult {
  bool ran = false;
  std::string not_run;  // why there is no replay (no config.toml, a config error, ...)
  mission::MissionConfig config;
  std::vector<ReplayedPlan> plans;
  std::vector<ReplayedCycle> cycles;
  std::vector<mission::FiducialRecord> records;
  std::string phase;  // the mission's phase after the last step
  std::size_t steps = 0;
  // The replay's events against the logged E lines, in order.
  bool matches_log = false;
  std::string comparison;  // one sentence: agreement, or the first difference
};

// The MissionConfig a run used: config.toml with the header's overrides. Throws
// std::runtime_error naming the file and key for a configuration error.
[[nodiscard]] mission::MissionConfig mission_config_of(const RunLogContents& log);

// Never throws: a replay that cannot run says why in `not_run`.
[[nodiscard]] ReplayResult replay_run(const RunLogContents& log);

}  // namespace fidseek::sim
