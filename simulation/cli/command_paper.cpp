// fidseek-sim paper: the paper's simulated experiment (1 to 3 cm/s in 0.25 cm/s steps, 30
// repetitions, every tool-down method, n_i = 5) in the paper's world and the hard one, with its
// figures and a report beside the paper's numbers; then the paper's future work, the 6DOF study
// (tilted tubes, every method, simulation/experiment/tilt_study.hpp) in tilt/.
#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <thread>

#include "simulation/cli/commands.hpp"
#include "simulation/cli/output_check.hpp"
#include "simulation/cli/progress_bar.hpp"
#include "simulation/cli/scenario_option.hpp"
#include "simulation/experiment/method_comparison.hpp"
#include "simulation/experiment/paper_report.hpp"
#include "simulation/experiment/sweep.hpp"
#include "simulation/experiment/tilt_study.hpp"

namespace fidseek::sim::cli {

namespace {

struct PaperOptionsCli {
  std::string output = "out/paper";
  std::string hard = "simulation/scenarios/hard.toml";
  int repetitions = 30;
  unsigned threads = 0;
  bool plots = true;
  std::string tilted = "simulation/scenarios/tilted.toml";
  bool tilt = true;
  TiltStudyOptions tilt_study;
};

// One world's sweep, its report files in `folder`, and its runs for the comparison.
WorldRuns run_world(const std::string& name, const Scenario& scenario, int repetitions,
                    unsigned threads, const std::string& folder, bool plots) {
  SweepSpec spec = sweep_from_scenario(scenario);
  // Upright tubes: the tool-down methods (the 6DOF ones have their own study, `tilt`).
  spec.methods.assign(std::begin(mission::kToolDownSearchMethods),
                      std::end(mission::kToolDownSearchMethods));
  spec.threads = threads;
  spec.repetitions = repetitions;
  ProgressBar bar(std::cerr, name);
  const auto start = std::chrono::steady_clock::now();
  PaperReportInputs inputs;
  inputs.results = run_sweep(
      scenario, spec, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.finish();
  inputs.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  inputs.threads = threads != 0 ? threads : std::thread::hardware_concurrency();
  inputs.scenario_name = scenario.source;
  inputs.summary = summarize(inputs.results);
  inputs.command = "fidseek-sim paper";
  inputs.planning_iterations = scenario.search.planning_iterations;
  write_paper_files(folder, inputs);
  if (plots) {
    std::string error;
    if (!render_plots(folder, error)) {
      throw std::runtime_error(error);
    }
  }
  std::cerr << "wrote " << folder << "/report.md (" << inputs.results.size() << " missions in "
            << inputs.wall_seconds << " s)\n";
  return WorldRuns{name, scenario.source, std::move(inputs.results)};
}

}  // namespace

void add_paper_command(CLI::App& app, const CommonOptions& common) {
  auto options = std::make_shared<PaperOptionsCli>();
  CLI::App* paper = app.add_subcommand(
      "paper", "Reproduce the paper's simulated experiment: plots, CSV, JSON, report.md");
  paper->add_option("--output", options->output, "output folder")->capture_default_str();
  paper->add_option("--threads", options->threads, "worker threads (default: one per core)");
  paper->add_flag("!--no-plots", options->plots, "skip running gnuplot (data and script only)");
  paper->add_option("--hard-scenario", options->hard, "the hard world's scenario")
      ->capture_default_str();
  paper->add_option("--repetitions", options->repetitions, "runs per method, speed and world")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  paper->add_option("--tilted-scenario", options->tilted, "the 6DOF study's tilted world")
      ->capture_default_str();
  add_tilt_study_options(*paper, options->tilt_study, "tilt-");
  paper->add_flag("!--no-tilt", options->tilt, "skip the 6DOF study (tilt/)");
  paper->callback([options, &common] {
    // The paper's world (the --scenario file or the built-in paper.toml) and the hard world,
    // each with every method on the same seeds; then the methods compared across both.
    check_output_folder(options->output, "--output");  // before the first mission
    // The 6DOF study's world is read before the first mission too: a bad file fails at once.
    std::optional<Scenario> tilted;
    std::optional<Scenario> surveyed;
    if (options->tilt) {
      tilted = load_scenario(options->tilted);
      surveyed = load_surveyed(options->tilt_study);
      if (surveyed) {
        check_surveyed_twin(*tilted, *surveyed);  // before the paper's and hard worlds run
      }
    }
    std::vector<WorldRuns> worlds;
    worlds.push_back(run_world("paper", load_scenario_option(common.scenario), options->repetitions,
                               options->threads, options->output, options->plots));
    worlds.push_back(run_world("hard", load_scenario(options->hard), options->repetitions,
                               options->threads, options->output + "/hard", options->plots));
    TiltStudy study;
    if (tilted) {
      options->tilt_study.threads = options->threads;
      options->tilt_study.plots = options->plots;
      study = run_tilt_study(*tilted, options->tilt_study, surveyed ? &*surveyed : nullptr);
      write_tilt_study(options->output + "/tilt", *tilted, study, options->tilt_study,
                       "fidseek-sim paper");
      std::cerr << "wrote " << options->output << "/tilt/report.md\n";
    }
    const std::string path = options->output + "/comparison.md";
    std::ofstream out(path);
    out << "# The methods compared, paper world and hard world\n\n"
        << options->repetitions << " repetitions per method and speed (1 to 3 cm/s), paired "
        << "seeds: every method meets the same worlds. Per-world reports: report.md (paper) and "
           "hard/report.md.\n\n";
    write_method_comparison(out, worlds);
    if (tilted) {
      out << "\n## The paper's future work: search in position and tilt (tilt/report.md)\n\n";
      write_tilt_sections(out, *tilted, study, options->tilt_study, "###", "tilt/");
    }
    if (!out) {
      throw std::runtime_error("cannot write " + path);
    }
    std::cerr << "wrote " << path << '\n';
  });
}

}  // namespace fidseek::sim::cli
