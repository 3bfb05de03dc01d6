// fidseek-sim paper: the paper's simulated experiment (1 to 3 cm/s in 0.25 cm/s steps, 10
// repetitions, both methods, n_i = 5) with its figures and a report beside the paper's numbers.
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "simulation/cli/commands.hpp"
#include "simulation/cli/output_check.hpp"
#include "simulation/cli/progress_bar.hpp"
#include "simulation/cli/scenario_option.hpp"
#include "simulation/experiment/paper_report.hpp"
#include "simulation/experiment/sweep.hpp"

namespace fidseek::sim::cli {

namespace {

struct PaperOptionsCli {
  std::string output = "out/paper";
  unsigned threads = 0;
  bool plots = true;
};

}  // namespace

void add_paper_command(CLI::App& app, const CommonOptions& common) {
  auto options = std::make_shared<PaperOptionsCli>();
  CLI::App* paper = app.add_subcommand(
      "paper", "Reproduce the paper's simulated experiment: plots, CSV, JSON, report.md");
  paper->add_option("--output", options->output, "output folder")->capture_default_str();
  paper->add_option("--threads", options->threads, "worker threads (default: one per core)");
  paper->add_flag("!--no-plots", options->plots, "skip running gnuplot (data and script only)");
  paper->callback([options, &common] {
    check_output_folder(options->output, "--output");  // before the first mission
    const Scenario scenario = load_scenario_option(common.scenario);
    SweepSpec spec = sweep_from_scenario(scenario);
    spec.threads = options->threads;
    ProgressBar bar(std::cerr, "paper");
    const auto start = std::chrono::steady_clock::now();
    PaperReportInputs inputs;
    inputs.results = run_sweep(
        scenario, spec, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    bar.finish();
    inputs.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    inputs.threads = spec.threads != 0 ? spec.threads : std::thread::hardware_concurrency();
    inputs.scenario_name = scenario.source;
    inputs.summary = summarize(inputs.results);
    inputs.command = "fidseek-sim paper";
    write_paper_files(options->output, inputs);
    if (options->plots) {
      std::string error;
      if (!render_plots(options->output, error)) {
        throw std::runtime_error(error);
      }
    }
    std::cerr << "wrote " << options->output << "/report.md (" << inputs.results.size()
              << " missions in " << inputs.wall_seconds << " s)\n";
  });
}

}  // namespace fidseek::sim::cli
