// fidseek-sim samples: the points of one planned search before and after base-velocity
// compensation, in execution order, as JSON (the content of the paper's figure 2). The plan is
// the first search the mission makes for the chosen fiducial in a simulated run.
#include <iostream>
#include <memory>

#include "simulation/cli/commands.hpp"
#include "simulation/cli/scenario_option.hpp"
#include "simulation/experiment/json_writer.hpp"
#include "simulation/experiment/mission_run.hpp"

namespace fidseek::sim::cli {

namespace {

struct SamplesOptionsCli {
  std::string method = "stochastic";
  double speed_cm_s = 2.0;
  int fiducial = 1;
  std::uint64_t seed = 1;
};

struct CapturedPlan {
  bool captured = false;
  double t0 = 0.0;
  std::vector<mission::Waypoint> waypoints;
};

}  // namespace

void add_samples_command(CLI::App& app, const CommonOptions& common) {
  auto options = std::make_shared<SamplesOptionsCli>();
  CLI::App* samples = app.add_subcommand(
      "samples", "Print one planned search before and after compensation as JSON (fig. 2)");
  samples->add_option("--method", options->method, "search method")
      ->check(CLI::IsMember(method_names()))
      ->capture_default_str();
  samples->add_option("--speed", options->speed_cm_s, "commanded base speed, cm/s")
      ->check(CLI::Range(0.1, 20.0))
      ->capture_default_str();
  samples->add_option("--fiducial", options->fiducial, "fiducial number (1-based)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  samples->add_option("--seed", options->seed, "world seed")->capture_default_str();
  samples->callback([options, &common] {
    const Scenario scenario = load_scenario_option(common.scenario);
    if (static_cast<std::size_t>(options->fiducial) > scenario.world.fiducials.size()) {
      throw CLI::ValidationError("--fiducial", "the scenario has only " +
                                                   std::to_string(scenario.world.fiducials.size()) +
                                                   " fiducials");
    }
    RunSpec spec;
    spec.method = parse_method(options->method);
    spec.speed = options->speed_cm_s / 100.0;
    spec.seed = options->seed;
    CapturedPlan plan;
    const int wanted = options->fiducial - 1;
    const RunObserver capture = [&plan, wanted](double, const mission::MissionOutputs& out,
                                                const mission::FiducialSearchMission& mission) {
      for (const mission::MissionEvent& e : out.events) {
        if (!plan.captured && e.fiducial == wanted &&
            (e.kind == mission::EventKind::kSearchStarted)) {
          plan.captured = true;
          plan.t0 = e.time;
          plan.waypoints.assign(mission.plan().begin(), mission.plan().end());
        }
      }
    };
    const RunResult result =
        run_mission(scenario, spec, scenario_reach(scenario), RunOptions{}, capture);
    JsonWriter json(std::cout);
    json.begin_object();
    json.key("method").value(options->method);
    json.key("speed_m_s").value(spec.speed);
    json.key("seed").value(static_cast<unsigned long long>(spec.seed));
    json.key("fiducial").value(options->fiducial);
    json.key("searched").value(plan.captured);
    if (!plan.captured) {
      json.key("note").value(
          result.fiducials[static_cast<std::size_t>(wanted)].record.search_time == 0.0
              ? "the approach hit the fiducial: no search was planned (try another --seed)"
              : "no search was planned for this fiducial");
    }
    json.key("t0_s").value(plan.t0);
    json.key("frame").value("base frame at t0, metres");
    json.key("points").begin_array();
    for (std::size_t k = 0; k < plan.waypoints.size(); ++k) {
      const mission::Waypoint& w = plan.waypoints[k];
      json.begin_object();
      json.key("order").value(static_cast<int>(k));
      json.key("planned").begin_array().value(w.planned_base.x()).value(w.planned_base.y());
      json.end_array();
      json.key("compensated").begin_array().value(w.target_base.x()).value(w.target_base.y());
      json.end_array();
      json.key("arrival_s").value(w.arrive - plan.t0);
      json.end_object();
    }
    json.end_array();
    json.end_object();
  });
}

}  // namespace fidseek::sim::cli
