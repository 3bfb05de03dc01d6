// Algorithm 1 driven by scripted inputs (scripted_world.hpp): the outcomes a user of the search
// expects, each derived from the set-up rather than from the mission's own output.

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "tests/algorithms/mission/scripted_world.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::Vec2;
using fidseek::mission::EventKind;
using fidseek::mission::FiducialSearchMission;
using fidseek::mission::FiducialState;
using fidseek::mission::MissionConfig;
using fidseek::mission::MissionEvent;
using fidseek::mission::MissionInputs;
using fidseek::mission::MissionOutputs;
using fidseek::mission::MissionPhase;
using fidseek::mission::SearchMethod;
using fidseek::test::ScriptedWorld;

namespace {

constexpr double kStep = 0.01;  // s, the mission's step in these scripts

struct EventTally {
  int approaches = 0;
  int searches = 0;
  int replans = 0;
  int points = 0;
  int intercepts = 0;
  int misses = 0;
  double last_miss_time = -1.0;
};

MissionConfig one_fiducial(SearchMethod method, const Vec2& believed, double speed) {
  MissionConfig config;
  config.method = method;
  static_cast<void>(config.fiducials.push_back(believed));
  config.base_speed = speed;
  config.start_velocity_sigma = 1e-4;
  return config;
}

// Runs until the mission ends or max_time passes; returns the tally of its events, each also
// handed to on_event as it happens (the mission as it stands right after the step, with the
// inputs of that step).
EventTally run(FiducialSearchMission& mission, ScriptedWorld& world, double max_time,
               const std::function<void(const MissionEvent&, const MissionInputs&)>& on_event) {
  EventTally tally;
  MissionInputs in;
  MissionOutputs out;
  world.advance(0.0, in);
  while (!mission.done() && world.time < max_time) {
    mission.step(in, out);
    world.apply(out);
    for (const auto& e : out.events) {
      if (on_event) {
        on_event(e, in);
      }
      tally.approaches += e.kind == EventKind::kApproach;
      tally.searches += e.kind == EventKind::kSearchStarted;
      tally.replans += e.kind == EventKind::kReplanned;
      tally.points += e.kind == EventKind::kPointReached;
      tally.intercepts += e.kind == EventKind::kIntercepted;
      if (e.kind == EventKind::kMissed) {
        ++tally.misses;
        tally.last_miss_time = e.time;
      }
    }
    world.advance(kStep, in);
  }
  return tally;
}

EventTally run(FiducialSearchMission& mission, ScriptedWorld& world, double max_time,
               const std::function<void(const MissionEvent&)>& on_event = {}) {
  return run(mission, world, max_time, [&](const MissionEvent& e, const MissionInputs&) {
    if (on_event) {
      on_event(e);
    }
  });
}

ScriptedWorld world_for(const MissionConfig& config, const Vec2& true_fiducial) {
  ScriptedWorld world;
  world.arm = config.arm;
  world.base_speed = config.base_speed;
  world.true_fiducials = {true_fiducial};
  // Start from the planner's ready configuration for a point beside the base.
  const fidseek::kinematics::ToolDownIk ik(config.arm);
  world.joints = ik.ready_seed(fidseek::Vec3(0.0, 0.25, -0.14));
  world.goal = world.joints;
  return world;
}

// The prior a belief started at `time` takes (FiducialSearchMission::start_belief, worked
// here from its parts): the filter's prediction to then, plus the aim's variance per axis.
fidseek::Mat2 belief_prior_at(const FiducialSearchMission& mission, const MissionConfig& config,
                              double time) {
  fidseek::estimation::ConstantVelocityFilter predicted = mission.filter();
  REQUIRE(predicted.predict(time - mission.filter_time()) ==
          fidseek::estimation::FilterStatus::kOk);
  const double aim = config.bayesian.aim_sigma;
  return predicted.position_marginal().covariance + aim * aim * fidseek::Mat2::Identity();
}

// The along-track half extent of a tool-down belief started on `prior` at heading 0.
double fresh_half_extent_u(const fidseek::Mat2& prior, const MissionConfig& config) {
  fidseek::search::BeliefGrid<fidseek::search::kBayesianGridSide> fresh;
  REQUIRE(fresh.reset(prior, 0.0, config.bayesian.grid) == fidseek::search::SearchStatus::kOk);
  return fresh.half_extent_u();
}

}  // namespace

SCENARIO("a fiducial exactly where it is expected is hit on arrival, without a search") {
  for (const SearchMethod method : {SearchMethod::kStochastic, SearchMethod::kSpiral}) {
    GIVEN(std::string("the ") + fidseek::mission::to_string(method) +
          " method and a fiducial at its believed position") {
      const Vec2 fiducial(0.40, 0.34);
      const MissionConfig config = one_fiducial(method, fiducial, 0.02);
      FiducialSearchMission mission(config);
      ScriptedWorld world = world_for(config, fiducial);
      WHEN("the base drives past it") {
        const EventTally tally = run(mission, world, 60.0);
        THEN("it is intercepted with t_i = 0 and no search is planned") {
          REQUIRE(mission.phase() == MissionPhase::kFinished);
          REQUIRE(tally.approaches == 1);
          REQUIRE(tally.intercepts == 1);
          REQUIRE(tally.searches == 0);
          const auto& record = mission.records()[0];
          REQUIRE(record.state == FiducialState::kIntercepted);
          REQUIRE(record.search_time == 0.0);
          REQUIRE(record.points_tried == 0);
          // The robot's belief is exact here, so e_i is at most the sensor's aperture.
          REQUIRE(record.position_error <= world.aperture + 1e-3);
        }
        THEN("the base is stopped at the end") { REQUIRE_FALSE(world.base_driving); }
      }
    }
  }
}

SCENARIO("a sensor that never fires ends with the fiducial missed once it leaves reach") {
  const Vec2 fiducial(0.40, 0.34);
  const MissionConfig config = one_fiducial(SearchMethod::kSpiral, fiducial, 0.03);
  FiducialSearchMission mission(config);
  ScriptedWorld world = world_for(config, fiducial);
  world.sensor_works = false;
  const EventTally tally = run(mission, world, 120.0);
  // The fiducial is 0.24 m beside the mount axis; it leaves reach when the mount is
  // sqrt(r^2 - 0.24^2) past it along x (r from the kinematics), and the mount is at x = 0.
  const double r = mission.reach().outer_radius;
  const double lateral = fiducial.y() - config.arm.mount.y;
  const double leave_time = (fiducial.x() + std::sqrt(r * r - lateral * lateral)) / 0.03;
  THEN("the mission searched, replanned while in reach, and then missed it") {
    REQUIRE(mission.phase() == MissionPhase::kFinished);
    REQUIRE(mission.records()[0].state == FiducialState::kMissed);
    REQUIRE(tally.intercepts == 0);
    REQUIRE(tally.searches == 1);
    REQUIRE(tally.replans >= 1);
    REQUIRE(tally.misses == 1);
    // Within one step (plus the filter's exactness here: odometry is exact) of leaving reach.
    REQUIRE(tally.last_miss_time == Approx(leave_time).margin(2 * kStep));
  }
}

SCENARIO(
    "with the base moving, a compensated search hits where the same search uncompensated "
    "misses") {
  // Believed at (0.40, 0.34); truly 2.5 cm further along y, outside the aperture of the approach,
  // so only a search finds it. The spiral is deterministic, so both runs search the same points.
  const Vec2 believed(0.40, 0.34);
  const Vec2 truth(0.40, 0.365);
  for (const double speed : {0.02, 0.03}) {
    GIVEN("the spiral search at " + std::to_string(speed) + " m/s") {
      MissionConfig config = one_fiducial(SearchMethod::kSpiral, believed, speed);
      WHEN("the search points are compensated for the base's motion (eq. 7)") {
        config.compensate_base_motion = true;
        FiducialSearchMission mission(config);
        ScriptedWorld world = world_for(config, truth);
        const EventTally tally = run(mission, world, 120.0);
        THEN("the fiducial is intercepted during the search") {
          REQUIRE(mission.records()[0].state == FiducialState::kIntercepted);
          REQUIRE(tally.searches == 1);
          REQUIRE(mission.records()[0].search_time > 0.0);
          REQUIRE(mission.records()[0].points_tried >= 1);
        }
      }
      WHEN("the same search is commanded uncompensated") {
        config.compensate_base_motion = false;
        FiducialSearchMission mission(config);
        ScriptedWorld world = world_for(config, truth);
        const EventTally tally = run(mission, world, 120.0);
        THEN("it misses") {
          REQUIRE(tally.searches == 1);
          REQUIRE(mission.records()[0].state == FiducialState::kMissed);
        }
      }
    }
  }
}

SCENARIO("an approach that cannot be planned says why, once, and the fiducial is missed") {
  // More retiming passes than a plan holds (kMaxRetimingIterations): retime() refuses every
  // plan with kInvalidParameters, the approach's included, so no search ever starts.
  const Vec2 fiducial(0.40, 0.34);
  MissionConfig config = one_fiducial(SearchMethod::kSpiral, fiducial, 0.03);
  config.retiming.iterations = fidseek::search::kMaxRetimingIterations + 1;
  FiducialSearchMission mission(config);
  ScriptedWorld world = world_for(config, fiducial);
  MissionInputs in;
  MissionOutputs out;
  int failures = 0;
  int status = -1;
  int approaches = 0;
  int misses = 0;
  world.advance(0.0, in);
  while (!mission.done() && world.time < 120.0) {
    mission.step(in, out);
    world.apply(out);
    for (const auto& e : out.events) {
      if (e.kind == EventKind::kPlanFailed) {
        ++failures;
        status = e.code;
        REQUIRE(e.fiducial == 0);
      }
      approaches += e.kind == EventKind::kApproach;
      misses += e.kind == EventKind::kMissed;
    }
    world.advance(kStep, in);
  }
  THEN("one plan_failed with the planner's status, no approach, the fiducial missed") {
    REQUIRE(mission.phase() == MissionPhase::kFinished);
    CHECK(failures == 1);  // retried every 0.1 s while in reach, told once
    CHECK(status == static_cast<int>(fidseek::search::SearchStatus::kInvalidParameters));
    CHECK(approaches == 0);
    CHECK(misses == 1);
    CHECK(mission.records()[0].state == FiducialState::kMissed);
    CHECK(mission.records()[0].plans == 0);
  }
}

SCENARIO("an interception updates the filter with the base position it implies") {
  // The base truly starts 8 mm behind where the robot believes; the first fiducial is found by
  // search, and the filter then knows the base is about 8 mm behind its dead reckoning.
  MissionConfig config;
  config.method = SearchMethod::kStochastic;
  static_cast<void>(config.fiducials.push_back(Vec2(0.40, 0.34)));
  static_cast<void>(config.fiducials.push_back(Vec2(0.90, 0.34)));
  config.base_speed = 0.02;
  config.start_velocity_sigma = 1e-4;
  FiducialSearchMission mission(config);
  ScriptedWorld world = world_for(config, Vec2(0.40, 0.34));
  world.true_fiducials.push_back(Vec2(0.90, 0.34));
  world.base_start = Vec2(-0.008, 0.0);
  const EventTally tally = run(mission, world, 120.0);
  THEN("both are intercepted and the filter's belief is within the aperture of the truth") {
    REQUIRE(tally.intercepts == 2);
    // The first hit corrected the filter (observed at the chord's midpoint once the beam left
    // the opening); its constant-velocity prediction now tracks the true base, which started
    // 8 mm behind the dead reckoning.
    MissionInputs no_odometry;
    const Vec2 believed = mission.believed_base_position(world.time, no_odometry);
    REQUIRE(std::abs(believed.x() - world.base_position().x()) <= world.aperture + 1e-3);
  }
}

SCENARIO("an operator abort and a stuck sensor stop the base and hold the arm") {
  const Vec2 fiducial(0.40, 0.34);
  const MissionConfig config = one_fiducial(SearchMethod::kStochastic, fiducial, 0.02);
  GIVEN("a running mission") {
    FiducialSearchMission mission(config);
    ScriptedWorld world = world_for(config, fiducial);
    MissionInputs in;
    MissionOutputs out;
    world.advance(0.0, in);
    mission.step(in, out);
    REQUIRE(out.base.drive);
    WHEN("the operator aborts") {
      world.advance(kStep, in);
      in.request = fidseek::mission::OperatorRequest::kAbort;
      mission.step(in, out);
      THEN("the base stops, no arm goal is sent and the run ends as aborted") {
        REQUIRE_FALSE(out.base.drive);
        REQUIRE_FALSE(out.arm.send);
        REQUIRE(mission.phase() == MissionPhase::kAborted);
        REQUIRE(out.events.size() == 1);
        REQUIRE(out.events[0].kind == EventKind::kRunAborted);
      }
    }
  }
  GIVEN("a sensor stuck on from the start") {
    FiducialSearchMission mission(config);
    ScriptedWorld world = world_for(config, fiducial);
    world.sensor_stuck_on = true;
    run(mission, world, 60.0);
    THEN("the mission faults after sensor_stuck_after instead of counting hits") {
      REQUIRE(mission.phase() == MissionPhase::kFaulted);
      REQUIRE(world.time == Approx(config.sensor_stuck_after).margin(2 * kStep));
      REQUIRE(mission.intercepted_count() == 0);
      REQUIRE_FALSE(world.base_driving);
    }
  }
}

SCENARIO("stepping the mission does not allocate, planning included") {
  const Vec2 believed(0.40, 0.34);
  for (const SearchMethod method : {SearchMethod::kStochastic, SearchMethod::kSpiral}) {
    MissionConfig config = one_fiducial(method, believed, 0.03);
    FiducialSearchMission mission(config);
    ScriptedWorld world = world_for(config, Vec2(0.40, 0.37));
    world.sensor_works = false;  // search, replan and miss: every path of the state machine
    MissionInputs in;
    MissionOutputs out;
    world.advance(0.0, in);
    int searches = 0;
    const std::size_t allocations = fidseek::test::count_allocations([&] {
      while (!mission.done() && world.time < 120.0) {
        mission.step(in, out);
        world.apply(out);
        for (const auto& e : out.events) {
          searches += e.kind == EventKind::kSearchStarted || e.kind == EventKind::kReplanned;
        }
        world.advance(kStep, in);
      }
    });
    REQUIRE(searches >= 2);
    REQUIRE(mission.phase() == MissionPhase::kFinished);
    REQUIRE(allocations == 0);
  }
}

SCENARIO("surveyed tube leans are refused unless there is one sound lean per fiducial") {
  MissionConfig config = one_fiducial(SearchMethod::kBayesian6dof, Vec2(0.9, 0.34), 0.02);
  const auto message = [&] {
    try {
      const FiducialSearchMission mission(config);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  GIVEN("one lean for the one fiducial, 10 deg toward +x") {
    static_cast<void>(config.tilt.tube_leans.push_back(Vec2(std::tan(0.1745), 0.0)));
    THEN("the mission takes it") { CHECK(message().empty()); }
  }
  GIVEN("two leans for the one fiducial") {
    static_cast<void>(config.tilt.tube_leans.push_back(Vec2::Zero()));
    static_cast<void>(config.tilt.tube_leans.push_back(Vec2::Zero()));
    THEN("it says the count is wrong") {
      CHECK(message() == "mission: tube_leans must give one lean per fiducial, or none");
    }
  }
  GIVEN("a lean of 0.6 rad, past tan(0.5 rad)") {
    static_cast<void>(config.tilt.tube_leans.push_back(Vec2(0.0, std::tan(0.6))));
    THEN("it names the lean") {
      CHECK(message() == "mission: a surveyed tube lean is not finite or over 0.5 rad");
    }
  }
}

SCENARIO("each tube is searched about its own surveyed lean") {
  // Two tubes surveyed leaning differently, a sensor that never fires: every search is the
  // mission's choice alone. Heading 0, so W and B agree and the leans compare directly.
  const Vec2 first(0.40, 0.34);
  const Vec2 second(0.60, 0.34);
  const Vec2 leans[] = {Vec2(0.05, -0.03), Vec2(-0.08, 0.02)};
  // The lean of each approach and of every search plan's first point, per fiducial, in the
  // order planned; the belief's lean prior whenever a search starts; the first tube's outcome.
  struct Seen {
    std::vector<std::vector<Vec2>> approach_leans = {{}, {}};
    std::vector<std::vector<Vec2>> plan_leans = {{}, {}};
    std::vector<Vec2> prior_means;
    FiducialState first_state = FiducialState::kPending;
  };
  const auto run_and_watch = [&](SearchMethod method) {
    MissionConfig config = one_fiducial(method, first, 0.03);
    static_cast<void>(config.fiducials.push_back(second));
    for (const Vec2& lean : leans) {
      static_cast<void>(config.tilt.tube_leans.push_back(lean));
    }
    FiducialSearchMission mission(config);
    ScriptedWorld world = world_for(config, first);
    world.sensor_works = false;
    Seen seen;
    static_cast<void>(run(mission, world, 200.0, [&](const MissionEvent& e) {
      const std::size_t i = mission.current_fiducial();
      const bool planned = e.kind == EventKind::kSearchStarted || e.kind == EventKind::kReplanned;
      if (i < 2 && !mission.plan().empty() && (planned || e.kind == EventKind::kApproach)) {
        (planned ? seen.plan_leans : seen.approach_leans)[i].push_back(mission.plan()[0].lean);
      }
      if (e.kind == EventKind::kSearchStarted && mission.tilt_belief() != nullptr) {
        seen.prior_means.push_back(mission.tilt_belief()->prior().mean);
      }
    }));
    seen.first_state = mission.records()[0].state;
    return seen;
  };
  const auto check_lean = [](const Vec2& got, const Vec2& want) {
    CHECK(got.x() == Approx(want.x()).margin(1e-12));
    CHECK(got.y() == Approx(want.y()).margin(1e-12));
  };
  GIVEN("spiral-6dof") {
    const Seen seen = run_and_watch(SearchMethod::kSpiral6dof);
    THEN("each approach leans with its tube, then its spirals: first so, then 0.1 along") {
      for (std::size_t i = 0; i < 2; ++i) {
        REQUIRE(seen.approach_leans[i].size() == 1);
        check_lean(seen.approach_leans[i][0], leans[i]);
        REQUIRE(seen.plan_leans[i].size() >= 2);
        check_lean(seen.plan_leans[i][0], leans[i]);
        check_lean(seen.plan_leans[i][1], leans[i] + Vec2(0.1, 0.0));
      }
    }
  }
  GIVEN("bayesian-6dof, the first tube missed, so the belief carries on to the second") {
    const Seen seen = run_and_watch(SearchMethod::kBayesian6dof);
    THEN("each approach leans with its tube, and each search's lean prior is centred on it") {
      REQUIRE(seen.first_state == FiducialState::kMissed);
      REQUIRE(seen.prior_means.size() == 2);
      for (std::size_t i = 0; i < 2; ++i) {
        REQUIRE(seen.approach_leans[i].size() == 1);
        check_lean(seen.approach_leans[i][0], leans[i]);
        CHECK(seen.prior_means[i] == leans[i]);
      }
    }
  }
  GIVEN("bayesian, a tool-down method, told the same survey") {
    const Seen seen = run_and_watch(SearchMethod::kBayesian);
    THEN("its approaches and searches keep the tool down") {
      for (std::size_t i = 0; i < 2; ++i) {
        REQUIRE(seen.approach_leans[i].size() == 1);
        CHECK(seen.approach_leans[i][0] == Vec2::Zero());
        REQUIRE_FALSE(seen.plan_leans[i].empty());
        CHECK(seen.plan_leans[i][0] == Vec2::Zero());
      }
    }
  }
}

SCENARIO("past a miss only a belief over position and lean carries on to the next tube") {
  // Two tubes 0.2 m apart, a sensor that never fires: the first is missed. A belief carried on
  // keeps the grid it was started on, sized from the filter's prediction at the first tube; a
  // belief started afresh at the second is sized from the prediction there, wider by the
  // distance driven since (the velocity's uncertainty grows the position's).
  const Vec2 first(0.40, 0.34);
  const Vec2 second(0.60, 0.34);
  struct Seen {
    std::vector<double> half_extents;  // the belief's along the track, at each approach
    double fresh_half_extent = -1.0;   // a belief started at the second approach from the filter
    fidseek::Mat2 fresh_prior = fidseek::Mat2::Zero();  // that prior, and
    fidseek::Mat2 covariance = fidseek::Mat2::Zero();   // the belief's moments then
    FiducialState first_state = FiducialState::kPending;
  };
  const auto run_and_watch = [&](SearchMethod method) {
    MissionConfig config = one_fiducial(method, first, 0.03);
    static_cast<void>(config.fiducials.push_back(second));
    FiducialSearchMission mission(config);
    ScriptedWorld world = world_for(config, first);
    world.sensor_works = false;
    Seen seen;
    static_cast<void>(run(mission, world, 200.0, [&](const MissionEvent& e) {
      if (e.kind != EventKind::kApproach) {
        return;
      }
      const auto* tilt = mission.tilt_belief();
      seen.half_extents.push_back(tilt ? tilt->half_extent_u() : mission.belief().half_extent_u());
      if (e.fiducial != 1) {
        return;
      }
      seen.covariance =
          tilt ? tilt->error_moments().covariance : mission.belief().moments().covariance;
      seen.fresh_prior = belief_prior_at(mission, config, e.time);
      seen.fresh_half_extent = fresh_half_extent_u(seen.fresh_prior, config);
    }));
    seen.first_state = mission.records()[0].state;
    return seen;
  };
  GIVEN("bayesian, a tool-down belief") {
    const Seen seen = run_and_watch(SearchMethod::kBayesian);
    THEN("the second tube's belief is the filter's prior, none of the first tube's misses in it") {
      REQUIRE(seen.first_state == FiducialState::kMissed);
      REQUIRE(seen.half_extents.size() == 2);
      CHECK(seen.half_extents[1] == Approx(seen.fresh_half_extent).epsilon(1e-12));
      CHECK(seen.half_extents[1] > 1.05 * seen.half_extents[0]);
      // The scale mixture's variance factor on the +-3 sigma box, as the report test derives
      // it: (0.8 + 0.2 * 0.99461 * 6.25 * 0.97333) / (0.8 + 0.2 * 0.99461) = 2.0123.
      CHECK(seen.covariance(0, 0) == Approx(2.0123 * seen.fresh_prior(0, 0)).epsilon(1e-2));
      CHECK(seen.covariance(1, 1) == Approx(2.0123 * seen.fresh_prior(1, 1)).epsilon(1e-2));
    }
  }
  GIVEN("bayesian-6dof, a belief over position and lean") {
    const Seen seen = run_and_watch(SearchMethod::kBayesian6dof);
    THEN("the second tube's belief is the first's, carried on with its misses") {
      REQUIRE(seen.first_state == FiducialState::kMissed);
      REQUIRE(seen.half_extents.size() == 2);
      CHECK(seen.half_extents[1] == seen.half_extents[0]);
      CHECK(seen.half_extents[1] < seen.fresh_half_extent / 1.05);
    }
  }
}

SCENARIO("the next fiducial's search starts from the filter with the last hit in it") {
  // The hit's observation waits for the falling edge (the chord's midpoint), which comes only
  // once the arm has left the opening for the next fiducial: that fiducial's approach, and the
  // belief it starts, come before the hit is in the filter. The base truly starts 30 mm behind
  // its dead reckoning (the start known to 15 mm), and the second tube, 80 mm on, comes into
  // reach as the first is hit. The hit moves the believed base back by those 30 mm, which
  // puts the second tube back ahead of the reach: not yet reached, so not missed.
  const Vec2 first(0.40, 0.34);
  const Vec2 second(0.48, 0.34);
  MissionConfig config = one_fiducial(SearchMethod::kBayesian, first, 0.03);
  static_cast<void>(config.fiducials.push_back(second));
  config.start_position_sigma = 0.015;
  FiducialSearchMission mission(config);
  ScriptedWorld world = world_for(config, first);
  world.true_fiducials.push_back(second);
  world.base_start = Vec2(-0.030, 0.0);
  double variance_at_hit = -1.0;       // the filter's along-track variance at the first hit,
  double variance_at_approach = -1.0;  // at the second's first approach,
  double variance_at_search = -1.0;    // and when its search started
  double belief_time = -1.0;           // its last approach: where its belief was started
  double search_half_extent = -1.0;    // the second search's belief, along the track
  double filter_half_extent = -1.0;    // a belief started then from the filter as it is now
  int second_approaches = 0;
  std::vector<double> approach_times;  // the second tube's
  std::vector<double> wait_times;      // its kWaitingForReach events
  bool pending_with_no_plan_at_wait = false;
  static_cast<void>(run(mission, world, 120.0, [&](const MissionEvent& e) {
    const double variance = mission.filter().covariance()(0, 0);
    if (e.kind == EventKind::kIntercepted && e.fiducial == 0) {
      variance_at_hit = variance;
    }
    if (e.kind == EventKind::kApproach && e.fiducial == 1) {
      if (second_approaches++ == 0) {
        variance_at_approach = variance;
      }
      belief_time = e.time;
      approach_times.push_back(e.time);
    }
    if (e.kind == EventKind::kWaitingForReach) {
      REQUIRE(e.fiducial == 1);
      wait_times.push_back(e.time);
      pending_with_no_plan_at_wait =
          mission.records()[1].state == FiducialState::kPending && mission.plan().empty();
    }
    if (e.kind == EventKind::kSearchStarted && e.fiducial == 1) {
      variance_at_search = variance;
      search_half_extent = mission.belief().half_extent_u();
      filter_half_extent =
          fresh_half_extent_u(belief_prior_at(mission, config, belief_time), config);
    }
  }));
  THEN("the first approach came before the hit reached the filter; the search came after") {
    REQUIRE(mission.records()[0].state == FiducialState::kIntercepted);
    REQUIRE(variance_at_hit > 0.0);
    CHECK(variance_at_approach == variance_at_hit);  // the hit was not yet in the filter
    // The hit narrowed the filter from 15 mm to ~5 mm (hit and aim).
    CHECK(variance_at_search < 0.25 * variance_at_hit);
    AND_THEN("the second tube was waited for again, not missed, and searched from the hit") {
      CHECK(second_approaches == 2);
      // The log says why there is a second approach: one wait, between the two, with the
      // tube pending and its plan dropped.
      REQUIRE(wait_times.size() == 1);
      REQUIRE(approach_times.size() == 2);
      CHECK(wait_times[0] > approach_times[0]);
      CHECK(wait_times[0] < approach_times[1]);
      CHECK(pending_with_no_plan_at_wait);
      CHECK(mission.records()[1].state == FiducialState::kIntercepted);
      REQUIRE(search_half_extent > 0.0);
      CHECK(search_half_extent == Approx(filter_half_extent).epsilon(1e-9));
    }
  }
}

SCENARIO("a report reads the bayesian belief as a base position with its moments") {
  const Vec2 fiducial(0.40, 0.34);
  MissionConfig config = one_fiducial(SearchMethod::kBayesian, fiducial, 0.03);
  config.start_position_sigma = 0.01;
  FiducialSearchMission mission(config);
  ScriptedWorld world = world_for(config, fiducial);
  world.sensor_works = false;  // every point misses
  bool seen_approach = false;
  bool seen_later_plan = false;
  Vec2 approach_mean = Vec2::Zero();
  Vec2 believed_base = Vec2::Zero();
  fidseek::Mat2 approach_covariance = fidseek::Mat2::Zero();
  fidseek::Mat2 prior = fidseek::Mat2::Zero();
  double approach_determinant = 0.0;  // of the belief over e itself, before G maps it
  double late_determinant = 0.0;
  static_cast<void>(run(mission, world, 60.0, [&](const MissionEvent& e, const MissionInputs& in) {
    const auto moments = mission.belief_base_moments(e.time, in);
    if (e.kind == EventKind::kApproach && moments) {
      seen_approach = true;
      approach_mean = moments->mean;
      approach_covariance = moments->covariance;
      approach_determinant = mission.belief().moments().covariance.determinant();
      believed_base = mission.believed_base_position(e.time, in);
      prior = belief_prior_at(mission, config, e.time);
    }
    if (e.kind == EventKind::kReplanned && moments && seen_approach && !seen_later_plan &&
        mission.records()[0].points_tried >= 8) {
      seen_later_plan = true;
      late_determinant = mission.belief().moments().covariance.determinant();
    }
  }));
  THEN("at the approach it is the filter's prior, widened by the grid's heavier tail") {
    REQUIRE(seen_approach);
    // The belief starts at the approach (G = I then), symmetric about the filter's mean.
    CHECK((approach_mean - believed_base).norm() < 1e-9);
    // The prior N(0, S) is the scale mixture (1 - eps) N(0, S) + eps N(0, kappa^2 S), eps 0.2,
    // kappa 2.5, on a box +-3 wide sigmas per track axis (belief_grid.hpp). Per axis the core
    // is whole (+-7.5 of its sigmas); the wide part keeps erf(3 / sqrt 2)^2 of its mass and
    // 1 - 6 phi(3) / erf(3 / sqrt 2) = 0.97333 of its variance: the factor is
    // (0.8 + 0.2 * 0.99461 * 6.25 * 0.97333) / (0.8 + 0.2 * 0.99461) = 2.0123.
    const double k = 3.0;
    const double kept = std::erf(k / std::sqrt(2.0));
    const double variance = 1.0 - 2.0 * k * std::exp(-0.5 * k * k) / std::sqrt(2.0 * M_PI) / kept;
    const double eps = config.bayesian.grid.tail_weight;
    const double kappa2 = config.bayesian.grid.tail_scale * config.bayesian.grid.tail_scale;
    const double factor =
        ((1.0 - eps) + eps * kept * kept * kappa2 * variance) / ((1.0 - eps) + eps * kept * kept);
    REQUIRE(std::abs(prior(0, 1)) < 1e-12);  // heading 0: the box is the grid's own axes
    CHECK(approach_covariance(0, 0) == Approx(factor * prior(0, 0)).epsilon(1e-2));
    CHECK(approach_covariance(1, 1) == Approx(factor * prior(1, 1)).epsilon(1e-2));
  }
  THEN("after eight misses it is no longer the prior: the misses moved mass to its edges") {
    REQUIRE(seen_later_plan);
    // The belief over e (no G: the growth with time left out): a hole where the points were,
    // the mass pushed outward, wider than the prior it came from.
    CHECK(late_determinant > approach_determinant);
  }
  THEN("a method without a belief has none to report") {
    MissionConfig spiral = one_fiducial(SearchMethod::kSpiral, fiducial, 0.03);
    FiducialSearchMission other(spiral);
    ScriptedWorld w = world_for(spiral, fiducial);
    bool any = false;
    static_cast<void>(run(other, w, 20.0, [&](const MissionEvent& e, const MissionInputs& in) {
      any = any || other.belief_base_moments(e.time, in).has_value();
    }));
    CHECK_FALSE(any);
  }
}
