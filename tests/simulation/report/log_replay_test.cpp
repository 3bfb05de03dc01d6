// The replay of fidseek-sim report on a spiral run written in the firmware's log format: a
// mission driven by the scripted world of tests/algorithms/mission (not the simulator), its
// inputs and events formatted by the firmware's own record writers, then read back, replayed
// and reported. Expected values come from the live mission and from eq. 1 and eq. 7 directly.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/kinematics/inverse_kinematics.hpp"
#include "firmware/config_file.hpp"
#include "firmware/run_record.hpp"
#include "simulation/report/log_replay.hpp"
#include "simulation/report/run_report.hpp"
#include "tests/algorithms/mission/scripted_world.hpp"
#include "tests/firmware/temporary_folder.hpp"

namespace fidseek::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 0.01;  // s, the firmware's 100 Hz

// One fiducial believed at (0.40, 0.34); spiral at 2 cm/s; every other key the default.
const char* const kConfig =
    "[fiducials]\nx_m = [0.40]\ny_m = [0.34]\n\n[mission]\nmethod = \"spiral\"\n"
    "speed_m_s = 0.02\n";
const char* const kHeader =
    "fidseek 0.1.0 run log v2: method spiral speed_m_s 0.02 heading_rad 0 seed 1 rate_hz 100 "
    "start_heading_rad 0 config config.toml";

struct LoggedRun {
  test::TemporaryFolder folder;
  std::vector<mission::FiducialRecord> records;  // the live mission's, one per fiducial
  int search_points = 0;                         // the first search_started event's point count
};

void append(std::string& log, std::size_t n, const char* buffer) { log.append(buffer, n); }

// What a logged run is flown with: its configuration and the truth the scripted world hides.
struct Flight {
  const char* config_text = kConfig;
  const char* header = kHeader;
  std::vector<Vec2> true_fiducials;
  Vec2 base_start = Vec2::Zero();  // where the base truly starts (W)
  double max_time = 40.0;          // s
};

// Drives the mission against the flight's world, writing the log as the firmware does (header,
// I before the step, E after it, stop note).
void fly(LoggedRun& run, const Flight& flight) {
  const firmware::FirmwareConfig config =
      firmware::load_config_text(flight.config_text, "config.toml");
  mission::FiducialSearchMission mission(config.mission);
  test::ScriptedWorld world;
  world.arm = config.mission.arm;
  world.base_speed = config.mission.base_speed;
  world.true_fiducials = flight.true_fiducials;
  world.base_start = flight.base_start;
  const kinematics::ToolDownIk ik(config.mission.arm);
  world.joints = ik.ready_seed(Vec3(0.0, 0.25, -0.14));
  world.goal = world.joints;

  std::string log;
  char buffer[firmware::kMaxRecordLength];
  append(log, firmware::format_note(0, 0.0, flight.header, buffer, sizeof buffer), buffer);
  mission::MissionInputs in;
  mission::MissionOutputs out;
  world.advance(0.0, in);
  std::uint64_t cycle = 0;
  while (!mission.done() && world.time < flight.max_time) {
    ++cycle;
    append(log, firmware::format_inputs(cycle, in, buffer, sizeof buffer), buffer);
    mission.step(in, out);
    for (const mission::MissionEvent& e : out.events) {
      append(log, firmware::format_event(cycle, e, buffer, sizeof buffer), buffer);
      if (e.kind == mission::EventKind::kSearchStarted && run.search_points == 0) {
        run.search_points = e.point;
      }
    }
    world.apply(out);
    world.advance(kStep, in);
  }
  append(log,
         firmware::format_note(cycle, world.time, "stop (finished): base STOP sent", buffer,
                               sizeof buffer),
         buffer);
  run.records.assign(mission.records().begin(), mission.records().end());
  std::ofstream(run.folder.path() + "/events.log") << log;
  std::ofstream(run.folder.path() + "/config.toml") << flight.config_text;
  std::ofstream(run.folder.path() + "/summary.json") << "{}\n";
}

// The spiral run: one fiducial 15 mm further along x than believed.
void fly(LoggedRun& run) {
  Flight flight;
  flight.true_fiducials = {Vec2(0.415, 0.34)};
  fly(run, flight);
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes the run's report into folder/report, as `fidseek-sim report` does with no truth.
RunReportInputs report_without_truth(const RunLogContents& log, const ReplayResult& replay,
                                     const std::string& folder) {
  RunReportInputs inputs;
  inputs.log = log;
  inputs.replay = replay;
  inputs.truth_source = "none in this test";
  inputs.command = "test";
  write_run_report(folder + "/report", inputs);
  return inputs;
}

SCENARIO("a logged spiral run replays to the mission's own decisions, plans and records") {
  GIVEN("a spiral run whose fiducial lies 15 mm past where it is believed") {
    LoggedRun run;
    fly(run);
    REQUIRE(run.records.size() == 1);
    REQUIRE(run.records[0].state == mission::FiducialState::kIntercepted);
    REQUIRE(run.records[0].plans >= 1);
    WHEN("its folder is read and replayed") {
      const RunLogContents log = read_run_log(run.folder.path());
      const ReplayResult replay = replay_run(log);
      THEN("the replay reproduces every logged event and the live mission's record") {
        REQUIRE(log.complete());
        REQUIRE(replay.ran);
        CHECK(replay.matches_log);
        REQUIRE(replay.records.size() == 1);
        CHECK(replay.records[0].search_time == run.records[0].search_time);
        CHECK(replay.records[0].position_error == run.records[0].position_error);
        CHECK(replay.records[0].points_tried == run.records[0].points_tried);
        CHECK(replay.records[0].plans == run.records[0].plans);
      }
      THEN("the first search lies on eq. 1's spiral about p_i, as many points as logged") {
        REQUIRE(replay.plans.size() >= 2);
        CHECK(replay.plans[0].kind == PlanKind::kApproach);
        const ReplayedPlan& search = replay.plans[1];
        CHECK(search.kind == PlanKind::kSearch);
        CHECK_FALSE(search.has_covariance);  // the spiral has no filter
        CHECK(static_cast<int>(search.points.size()) == run.search_points);
        // r = a phi, a = pitch / 2 pi (12 mm per turn), phi a multiple of pi/5, r <= 4 cm.
        const double a = 0.012 / (2.0 * kPi);
        for (const ReplayedPoint& p : search.points) {
          const double r = (p.planned_world - Vec2(0.40, 0.34)).norm();
          const double steps = r / (a * kPi / 5.0);
          CHECK(std::abs(steps - std::round(steps)) < 1e-6);
          CHECK(r <= 0.04 + 1e-9);
        }
      }
      THEN("each compensated point trails its planned point by v_b (T_k - t0) (eq. 7)") {
        const ReplayedPlan& search = replay.plans[1];
        for (const ReplayedPoint& p : search.points) {
          // heading 0, v_b = 0.02 m/s along x: s_hat_k = s_k - v_b (T_k - t0), T_k the
          // time the point is held (arrival plus settle), so only x moves back. Alg. 2 stops
          // after n_i = 5 iterations, so T_k and the compensation agree to the last
          // iteration's change (README: RMSE ~1e-4 m for a spiral; 0.5 mm bounds one point), not
          // exactly; the compensations themselves are 20 to 190 mm.
          CHECK(std::abs(p.compensated_world.y() - p.planned_world.y()) < 1e-12);
          CHECK(p.planned_world.x() - p.compensated_world.x() ==
                Approx(0.02 * (p.settled - search.time)).margin(5e-4));
        }
      }
      THEN("the points marked reached are the logged point_reached events, in order") {
        std::vector<Vec2> logged;
        for (const LoggedEvent& e : log.events) {
          if (e.kind == "point_reached") {
            logged.push_back(e.position);
          }
        }
        std::vector<Vec2> reached;
        for (const ReplayedPlan& plan : replay.plans) {
          for (const ReplayedPoint& p : plan.points) {
            if (p.reached) {
              reached.push_back(p.planned_world);
            }
          }
        }
        CHECK(static_cast<int>(logged.size()) == run.records[0].points_tried);
        CHECK(reached == logged);
      }
      AND_WHEN("its header names a method there is none of") {
        RunLogContents bad = log;
        bad.header.method = "zigzag";
        const ReplayResult refused = replay_run(bad);
        THEN("the replay does not run and says which file and which method") {
          CHECK_FALSE(refused.ran);
          CHECK(refused.not_run.find("/events.log: the header's --method") != std::string::npos);
          CHECK(refused.not_run.find("\"bayesian-6dof\"") != std::string::npos);
          CHECK(refused.not_run.find("found \"zigzag\"") != std::string::npos);
        }
      }
      AND_WHEN("it is reported") {
        const RunReportInputs inputs = report_without_truth(log, replay, run.folder.path());
        const std::string report = read(run.folder.path() + "/report/report.md");
        THEN("the report is complete, agrees with the replay and draws no ellipse for it") {
          CHECK(report.find("**Complete** run log") != std::string::npos);
          CHECK(report.find("reproduces all") != std::string::npos);
          const std::string plans = read(run.folder.path() + "/report/plans.dat");
          CHECK(plans.find(" nan nan nan ") != std::string::npos);
          const RunFigures figures = run_figures(inputs);
          CHECK(figures.intercepted == 1);
          CHECK(figures.worst_error == run.records[0].position_error);
        }
      }
    }
  }
}

// The search-after-a-hit world of mission_test: bayesian at 3 cm/s, the base truly starting
// 30 mm behind its dead reckoning (the start known to 15 mm), the second tube 80 mm past the
// first. The first hit's observation moves the believed base back and puts the second tube
// ahead of the reach again: it is waited for, and approached a second time.
const char* const kWaitConfig =
    "[fiducials]\nx_m = [0.40, 0.48]\ny_m = [0.34, 0.34]\n\n[mission]\nmethod = \"bayesian\"\n"
    "speed_m_s = 0.03\nstart_position_sigma_m = 0.015\nstart_velocity_sigma_m_s = 0.0001\n";
const char* const kWaitHeader =
    "fidseek 0.1.0 run log v2: method bayesian speed_m_s 0.03 heading_rad 0 seed 1 rate_hz 100 "
    "start_heading_rad 0 config config.toml";

SCENARIO("a logged run with a wait for the reach replays to the same decisions and plans") {
  GIVEN("a bayesian run whose second tube is put back ahead of the reach by the first hit") {
    LoggedRun run;
    Flight flight;
    flight.config_text = kWaitConfig;
    flight.header = kWaitHeader;
    flight.true_fiducials = {Vec2(0.40, 0.34), Vec2(0.48, 0.34)};
    flight.base_start = Vec2(-0.030, 0.0);
    flight.max_time = 120.0;
    fly(run, flight);
    REQUIRE(run.records.size() == 2);
    REQUIRE(run.records[0].state == mission::FiducialState::kIntercepted);
    WHEN("its folder is read and replayed") {
      const RunLogContents log = read_run_log(run.folder.path());
      int waits = 0;
      for (const LoggedEvent& e : log.events) {
        waits += e.kind == "waiting_for_reach" ? 1 : 0;
      }
      const ReplayResult replay = replay_run(log);
      THEN("the wait is logged once and replayed, the second tube's plans begin anew after it") {
        REQUIRE(waits == 1);
        INFO(replay.not_run);
        REQUIRE(replay.ran);
        CHECK(replay.matches_log);
        REQUIRE(replay.records.size() == 2);
        CHECK(replay.records[1].state == run.records[1].state);
        CHECK(replay.records[1].plans == run.records[1].plans);
        // The second tube's plans: an approach dropped at the wait, then an approach again
        // before any search of it.
        int approaches = 0;
        bool searched_before_second_approach = false;
        for (const ReplayedPlan& plan : replay.plans) {
          if (plan.fiducial != 1) {
            continue;
          }
          if (plan.kind == PlanKind::kApproach) {
            ++approaches;
          } else if (approaches < 2) {
            searched_before_second_approach = true;
          }
        }
        CHECK(approaches == 2);
        CHECK_FALSE(searched_before_second_approach);
      }
      THEN("every plan carries the belief it was made from: a 2-sigma ellipse to draw") {
        REQUIRE(replay.ran);
        REQUIRE_FALSE(replay.plans.empty());
        for (const ReplayedPlan& plan : replay.plans) {
          CHECK(plan.has_covariance);
          // A covariance: finite, symmetric, positive definite.
          CHECK(plan.belief_covariance.allFinite());
          CHECK(std::abs(plan.belief_covariance(0, 1) - plan.belief_covariance(1, 0)) <=
                1e-12 * plan.belief_covariance.trace());
          CHECK(plan.belief_covariance.determinant() > 0.0);
        }
      }
      AND_WHEN("it is reported") {
        static_cast<void>(report_without_truth(log, replay, run.folder.path()));
        const std::string report = read(run.folder.path() + "/report/report.md");
        const std::string plans = read(run.folder.path() + "/report/plans.dat");
        const std::string script = read(run.folder.path() + "/report/plots.gp");
        THEN("every plan has its ellipse, the note says whose, the panels name the belief") {
          // No ellipse columns left empty (the truth's columns are, with no truth here).
          CHECK(plans.find(" nan nan nan ") == std::string::npos);
          // Each row of the plans table ends "| <major> x <minor> |", never "| - |".
          std::size_t rows = 0;
          for (std::size_t at = report.find("\n| "); at != std::string::npos;
               at = report.find("\n| ", at + 1)) {
            const std::string row = report.substr(at + 1, report.find('\n', at + 1) - at - 1);
            if (row.find(" | approach | ") != std::string::npos ||
                row.find(" | search | ") != std::string::npos ||
                row.find(" | replan | ") != std::string::npos) {
              ++rows;
              CHECK(row.find(" x ") != std::string::npos);
              CHECK(row.find("| - |") == std::string::npos);
            }
          }
          CHECK(rows == replay.plans.size());
          CHECK(report.find("(bayesian: the base and ellipse are the belief's mean") !=
                std::string::npos);
          CHECK(script.find("red ring: 2σ of the belief planned from") != std::string::npos);
          // The panels' ring sits at p_i less the belief's offset (plans.dat columns 15, 16).
          CHECK(script.find("?-1000*$15:1/0):(-1000*$16)") != std::string::npos);
        }
      }
    }
  }
}

}  // namespace
}  // namespace fidseek::sim
