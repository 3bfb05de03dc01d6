// fidseek-sim ladder: the difficulty ladder between the paper's world and the hard one
// (simulation/world/scenario_ladder.hpp), every method on the same seeds per rung, as a
// markdown table of n_f with its 95 % interval per method and rung, and a CSV of every run.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "simulation/cli/commands.hpp"
#include "simulation/cli/output_check.hpp"
#include "simulation/cli/readable_range.hpp"
#include "simulation/cli/scenario_option.hpp"
#include "simulation/experiment/confidence.hpp"
#include "simulation/experiment/results.hpp"
#include "simulation/experiment/sweep.hpp"
#include "simulation/world/scenario_ladder.hpp"

namespace fidseek::sim::cli {

namespace {

struct LadderOptionsCli {
  std::string hard = "simulation/scenarios/hard.toml";
  std::vector<double> rungs{0.0, 0.25, 0.5, 0.75, 1.0};
  int repetitions = 10;
  unsigned threads = 0;
  std::string csv = "ladder.csv";
};

}  // namespace

void add_ladder_command(CLI::App& app, const CommonOptions& common) {
  auto options = std::make_shared<LadderOptionsCli>();
  CLI::App* ladder = app.add_subcommand(
      "ladder", "Every method on a difficulty ladder from the paper's world to the hard one");
  ladder->add_option("--hard-scenario", options->hard, "the ladder's top rung")
      ->capture_default_str();
  ladder->add_option("--rungs", options->rungs, "difficulties, 0 (the --scenario world) to 1")
      ->check(readable_range(0.0, 1.0));
  ladder->add_option("--repetitions", options->repetitions, "runs per method, speed and rung")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  ladder->add_option("--threads", options->threads, "worker threads (default: one per core)");
  ladder->add_option("--csv", options->csv, "CSV of every run (with a rung column)")
      ->capture_default_str();
  ladder->callback([options, &common] {
    check_output_file(options->csv, "--csv");
    const Scenario easy = load_scenario_option(common.scenario);
    const Scenario hard = load_scenario(options->hard);
    std::ofstream csv(options->csv);
    std::cout << "| difficulty |";
    for (const mission::SearchMethod m : mission::kToolDownSearchMethods) {
      std::cout << ' ' << mission::to_string(m) << " n_f |";
    }
    std::cout << "\n|---|";
    for (std::size_t k = 0; k < std::size(mission::kToolDownSearchMethods); ++k) {
      std::cout << "---|";
    }
    std::cout << '\n';
    for (const double lambda : options->rungs) {
      const Scenario rung = interpolate_worlds(easy, hard, lambda);
      SweepSpec spec = sweep_from_scenario(rung);
      spec.methods.assign(std::begin(mission::kToolDownSearchMethods),
                          std::end(mission::kToolDownSearchMethods));
      spec.repetitions = options->repetitions;
      spec.threads = options->threads;
      const std::vector<RunResult> results = run_sweep(rung, spec);
      csv << "# difficulty " << lambda << '\n';
      write_runs_csv(csv, results);
      std::cout << "| " << lambda << " |";
      for (const mission::SearchMethod m : mission::kToolDownSearchMethods) {
        const MeanInterval nf = mean_interval(run_values(results, m, RunMetric::kIntercepted));
        char text[48];
        std::snprintf(text, sizeof text, " %.2f +- %.2f |", nf.mean, nf.half_width);
        std::cout << text;
      }
      std::cout << std::endl;
    }
    if (!csv) {
      throw OutputError("--csv " + options->csv + ": cannot write");
    }
  });
}

}  // namespace fidseek::sim::cli
