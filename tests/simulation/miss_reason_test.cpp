// miss_reason: the words `fidseek-sim run` gives each missed fiducial, one branch each, from
// hand-made records and events.
#include "simulation/experiment/miss_reason.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "algorithms/search/search_status.hpp"

namespace {

using fidseek::mission::EventKind;
using fidseek::mission::FiducialRecord;
using fidseek::mission::FiducialState;
using fidseek::mission::MissionEvent;
using fidseek::sim::miss_reason;

MissionEvent event(EventKind kind, int fiducial, int code = 0) {
  MissionEvent e;
  e.kind = kind;
  e.fiducial = fiducial;
  e.code = code;
  return e;
}

FiducialRecord missed(int points, int plans) {
  FiducialRecord r;
  r.state = FiducialState::kMissed;
  r.points_tried = points;
  r.plans = plans;
  return r;
}

}  // namespace

SCENARIO("a missed fiducial's reason names what the mission saw of it") {
  GIVEN("a fiducial that was found") {
    FiducialRecord found;
    found.state = FiducialState::kIntercepted;
    THEN("there is no reason") {
      CHECK(miss_reason(0, found, {event(EventKind::kApproach, 0)}).empty());
    }
  }
  GIVEN("a fiducial never approached") {
    THEN("it was never in reach") {
      CHECK(miss_reason(1, missed(0, 0), {event(EventKind::kApproach, 0)}) ==
            "never within the arm's reach before the base passed it (the target out of reach)");
    }
  }
  GIVEN("a fiducial whose approach could not be planned") {
    const std::vector<MissionEvent> events = {event(
        EventKind::kPlanFailed, 0, static_cast<int>(fidseek::search::SearchStatus::kNotFinite))};
    THEN("the planner's status is named, with what usually causes it") {
      CHECK(miss_reason(0, missed(0, 0), events) ==
            std::string("nothing could be planned: ") +
                fidseek::search::to_string(fidseek::search::SearchStatus::kNotFinite) +
                ": the filter's noise settings give no usable covariance");
    }
  }
  GIVEN("a fiducial approached that left reach before a search") {
    THEN("the approach is blamed") {
      CHECK(miss_reason(0, missed(0, 0), {event(EventKind::kApproach, 0)}) ==
            "it left the arm's reach during the approach, before a search plan");
    }
  }
  GIVEN("a fiducial searched for 12 points in 3 plans") {
    std::vector<MissionEvent> events = {event(EventKind::kApproach, 2),
                                        event(EventKind::kSearchStarted, 2)};
    THEN("the search is counted") {
      CHECK(miss_reason(2, missed(12, 3), events) ==
            "searched 12 points in 3 plan(s) without a hit");
    }
    AND_WHEN("it had been put back ahead of the reach once, and another fiducial twice") {
      events.push_back(event(EventKind::kWaitingForReach, 2));
      events.push_back(event(EventKind::kApproach, 2));
      events.push_back(event(EventKind::kWaitingForReach, 1));
      events.push_back(event(EventKind::kWaitingForReach, 1));
      THEN("its own wait is told, the other fiducial's are not") {
        CHECK(miss_reason(2, missed(12, 3), events) ==
              "searched 12 points in 3 plan(s) without a hit, waited for 1 time(s) out of reach "
              "ahead of the arm");
      }
    }
  }
}
