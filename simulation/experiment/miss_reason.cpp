#include "simulation/experiment/miss_reason.hpp"

#include "algorithms/search/search_status.hpp"

namespace fidseek::sim {

namespace {

// What usually makes the planner return `status` in a scenario (algorithms/search/).
const char* status_hint(search::SearchStatus status) {
  switch (status) {
    case search::SearchStatus::kInvalidParameters:
      return "a planning parameter outside what the planner takes (planning_iterations at "
             "most 16; pitches, radii, steps and counts positive)";
    case search::SearchStatus::kCapacityExceeded:
      return "more search points than a plan holds (a grid pitch too fine, or a spiral too "
             "large for its pitch)";
    case search::SearchStatus::kNoReachablePoint:
      return "no search point within the arm's reach (the target out of reach: search height, "
             "spiral radius or the fiducial's distance from the track)";
    case search::SearchStatus::kCovarianceNotPositive:
    case search::SearchStatus::kNotFinite:
      return "the filter's noise settings give no usable covariance";
    case search::SearchStatus::kCellIndexOutOfRange:
    case search::SearchStatus::kModelFailure:
    case search::SearchStatus::kOk:
      break;
  }
  return "see the planner's status";
}

}  // namespace

std::string miss_reason(std::size_t index, const mission::FiducialRecord& record,
                        const std::vector<mission::MissionEvent>& events) {
  if (record.state != mission::FiducialState::kMissed) {
    return {};
  }
  const int fiducial = static_cast<int>(index);
  bool approached = false;
  int waits = 0;
  for (const mission::MissionEvent& e : events) {
    if (e.fiducial != fiducial) {
      continue;
    }
    approached = approached || e.kind == mission::EventKind::kApproach;
    waits += e.kind == mission::EventKind::kWaitingForReach ? 1 : 0;
    if (e.kind == mission::EventKind::kPlanFailed && record.plans == 0) {
      const auto status = static_cast<search::SearchStatus>(e.code);
      return std::string("nothing could be planned: ") + search::to_string(status) + ": " +
             status_hint(status);
    }
  }
  if (!approached) {
    return "never within the arm's reach before the base passed it (the target out of reach)";
  }
  if (record.plans == 0) {
    return "it left the arm's reach during the approach, before a search plan";
  }
  std::string reason = "searched " + std::to_string(record.points_tried) + " points in " +
                       std::to_string(record.plans) + " plan(s) without a hit";
  if (waits > 0) {  // kWaitingForReach: put back ahead of the reach after its approach
    reason += ", waited for " + std::to_string(waits) + " time(s) out of reach ahead of the arm";
  }
  return reason;
}

}  // namespace fidseek::sim
