// Short English names of the mission's enumerations, for logs, the console and JSON.
#include "algorithms/mission/fiducial_record.hpp"
#include "algorithms/mission/mission_config.hpp"
#include "algorithms/mission/mission_io.hpp"

#include <cstring>

namespace fidseek::mission {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kRunStarted:
      return "run_started";
    case EventKind::kApproach:
      return "approach";
    case EventKind::kSearchStarted:
      return "search_started";
    case EventKind::kPointReached:
      return "point_reached";
    case EventKind::kReplanned:
      return "replanned";
    case EventKind::kIntercepted:
      return "intercepted";
    case EventKind::kForeignReflector:
      return "foreign_reflector";
    case EventKind::kMissed:
      return "missed";
    case EventKind::kWaitingForReach:
      return "waiting_for_reach";
    case EventKind::kPlanFailed:
      return "plan_failed";
    case EventKind::kSensorStuck:
      return "sensor_stuck";
    case EventKind::kRunFinished:
      return "run_finished";
    case EventKind::kRunAborted:
      return "run_aborted";
  }
  return "?";
}

const char* to_string(SearchMethod method) {
  switch (method) {
    case SearchMethod::kStochastic:
      return "stochastic";
    case SearchMethod::kSpiral:
      return "spiral";
    case SearchMethod::kBayesian:
      return "bayesian";
    case SearchMethod::kSpiralFilter:
      return "spiral-filter";
    case SearchMethod::kBayesian6dof:
      return "bayesian-6dof";
    case SearchMethod::kSpiral6dof:
      return "spiral-6dof";
  }
  return "?";
}

bool parse_search_method(const char* name, SearchMethod& method) {
  for (const SearchMethod m : kAllSearchMethods) {
    if (std::strcmp(name, to_string(m)) == 0) {
      method = m;
      return true;
    }
  }
  return false;
}

const char* to_string(FiducialState state) {
  switch (state) {
    case FiducialState::kPending:
      return "pending";
    case FiducialState::kApproaching:
      return "approaching";
    case FiducialState::kSearching:
      return "searching";
    case FiducialState::kIntercepted:
      return "intercepted";
    case FiducialState::kMissed:
      return "missed";
  }
  return "?";
}

}  // namespace fidseek::mission
