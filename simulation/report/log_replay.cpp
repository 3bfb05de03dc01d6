#include "simulation/report/log_replay.hpp"

#include <algorithm>
#include <exception>
#include <memory>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "firmware/config_file.hpp"

namespace fidseek::sim {

namespace {

using mission::EventKind;
using mission::MissionEvent;

bool same_event(const MissionEvent& replayed, const LoggedEvent& logged) {
  return logged.kind == mission::to_string(replayed.kind) && logged.fiducial == replayed.fiducial &&
         logged.point == replayed.point && logged.code == replayed.code &&
         logged.time == replayed.time && logged.position.x() == replayed.position.x() &&
         logged.position.y() == replayed.position.y();
}

std::string describe(const MissionEvent& e) {
  return std::string(mission::to_string(e.kind)) + " fiducial " + std::to_string(e.fiducial) +
         " point " + std::to_string(e.point) + " at t = " + std::to_string(e.time) + " s";
}

ReplayedPlan capture_plan(const mission::FiducialSearchMission& m, const MissionEvent& why,
                          const mission::MissionInputs& in) {
  ReplayedPlan plan;
  plan.kind = why.kind == EventKind::kApproach        ? PlanKind::kApproach
              : why.kind == EventKind::kSearchStarted ? PlanKind::kSearch
                                                      : PlanKind::kReplan;
  plan.time = why.time;
  plan.fiducial = why.fiducial;
  plan.belief_mean = m.believed_base_position(why.time, in);
  if (m.config().method == mission::SearchMethod::kStochastic) {
    // Eq. 6 as the mission samples it by default: Sigma(t|t) of the last update
    // (fiducial_search_mission.cpp plan_search). With sampling = "predicted" the sampler used
    // the wider prediction; the report says which.
    plan.has_covariance = true;
    plan.belief_covariance = m.filter().position_marginal().covariance;
  } else if (const auto belief = m.belief_base_moments(why.time, in)) {
    // The bayesian methods plan from their belief, the filter's prediction after the misses
    // told to it: its mean and the moments of what is left.
    plan.belief_offset = belief->mean - plan.belief_mean;
    plan.belief_mean = belief->mean;
    plan.has_covariance = true;
    plan.belief_covariance = belief->covariance;
  }
  const double heading = m.believed_heading(in);
  for (const mission::Waypoint& w : m.plan()) {
    ReplayedPoint p;
    p.planned_world = w.planned_world;
    // base_at_t0 + R(heading) s_hat_k, with base_at_t0 = planned_world - R(heading) s_k.
    p.compensated_world = w.planned_world + rotate(heading, w.target_base - w.planned_base);
    p.arrive = w.arrive;
    p.settled = w.settled;
    plan.points.push_back(p);
  }
  return plan;
}

}  // namespace

const char* to_string(PlanKind kind) {
  switch (kind) {
    case PlanKind::kApproach:
      return "approach";
    case PlanKind::kSearch:
      return "search";
    case PlanKind::kReplan:
      return "replan";
  }
  return "unknown";
}

mission::MissionConfig mission_config_of(const RunLogContents& log) {
  firmware::FirmwareConfig config =
      firmware::load_config_text(*log.config_text, log.folder + "/config.toml");
  // The header carries what the command line may have overridden (firmware/README.md, Replay),
  // applied as the firmware applied it at start-up (and as firmware/run_replay.cpp does).
  firmware::ConfigOverrides overrides;
  overrides.method = log.header.method;
  overrides.speed_m_s = log.header.speed_m_s;
  try {
    firmware::apply_overrides(overrides, config);
  } catch (const firmware::ConfigError& e) {
    throw std::runtime_error(log.folder + "/events.log: the header's " + e.what());
  }
  mission::MissionConfig m = config.mission;
  m.base_heading = log.header.heading_rad;
  m.seed = log.header.seed;
  return m;
}

ReplayResult replay_run(const RunLogContents& log) {
  ReplayResult r;
  if (!log.config_text) {
    r.not_run = "the run folder has no config.toml (the firmware copies it at start-up)";
    return r;
  }
  try {
    r.config = mission_config_of(log);
  } catch (const std::exception& e) {
    r.not_run = std::string("its configuration does not load: ") + e.what();
    return r;
  }
  std::unique_ptr<mission::FiducialSearchMission> mission;
  try {
    mission = std::make_unique<mission::FiducialSearchMission>(r.config);
  } catch (const std::exception& e) {
    r.not_run = std::string("the mission refuses its configuration: ") + e.what();
    return r;
  }
  mission::MissionOutputs out;
  std::vector<MissionEvent> events;
  ReplayedPlan* active = nullptr;
  for (const LoggedInput& input : log.inputs) {
    if (!input.stepped) {
      break;  // a device fault read in this cycle: the mission was not stepped, the run stopped
    }
    mission->step(input.inputs, out);
    ++r.steps;
    for (const MissionEvent& e : out.events) {
      events.push_back(e);
      if (e.kind == EventKind::kApproach || e.kind == EventKind::kSearchStarted ||
          e.kind == EventKind::kReplanned) {
        r.plans.push_back(capture_plan(*mission, e, input.inputs));
        active = &r.plans.back();
      } else if (e.kind == EventKind::kPointReached && active != nullptr && e.point >= 0 &&
                 static_cast<std::size_t>(e.point) < active->points.size()) {
        active->points[static_cast<std::size_t>(e.point)].reached = true;
      } else if (e.kind == EventKind::kIntercepted || e.kind == EventKind::kMissed ||
                 e.kind == EventKind::kWaitingForReach) {
        active = nullptr;  // the plan is over (a wait's plan was dropped: a new approach follows)
      }
    }
    if (active != nullptr) {
      const std::size_t started = std::min(mission->plan_progress(), active->points.size());
      for (std::size_t k = 0; k < started; ++k) {
        active->points[k].started = true;
      }
    }
    r.cycles.push_back(
        {input.inputs.time, mission->believed_base_position(input.inputs.time, input.inputs)});
  }
  r.ran = true;
  r.phase = mission::to_string(mission->phase());
  for (const mission::FiducialRecord& record : mission->records()) {
    r.records.push_back(record);
  }
  // The replay against the log.
  std::size_t k = 0;
  for (; k < events.size() && k < log.events.size(); ++k) {
    if (!same_event(events[k], log.events[k])) {
      r.comparison = "the replay differs from events.log:" + std::to_string(log.events[k].line) +
                     ": replayed " + describe(events[k]) + ", logged " + log.events[k].kind +
                     " fiducial " + std::to_string(log.events[k].fiducial) + " point " +
                     std::to_string(log.events[k].point);
      return r;
    }
  }
  if (log.events.size() > events.size()) {
    r.comparison =
        "the log holds " + std::to_string(log.events.size() - events.size()) +
        " event(s) past the replay's last (events.log:" + std::to_string(log.events[k].line) + ")";
    return r;
  }
  r.matches_log = true;
  r.comparison = "the replay through the mission code reproduces all " +
                 std::to_string(log.events.size()) + " logged events bit for bit";
  if (events.size() > log.events.size()) {
    r.comparison += "; it adds " + std::to_string(events.size() - log.events.size()) +
                    " the log lost when it was cut off";
  }
  return r;
}

}  // namespace fidseek::sim
