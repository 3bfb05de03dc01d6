// fidseek-sim sweep: methods x speeds x repetitions on every core; a CSV row per fiducial per
// run and a JSON summary (mean, median, quartiles, min, max per method and speed).
#include <fstream>
#include <iostream>
#include <memory>

#include "simulation/cli/commands.hpp"
#include "simulation/cli/output_check.hpp"
#include "simulation/cli/progress_bar.hpp"
#include "simulation/cli/scenario_option.hpp"
#include "simulation/experiment/results.hpp"
#include "simulation/experiment/sweep.hpp"

namespace fidseek::sim::cli {

namespace {

struct SweepOptionsCli {
  std::vector<std::string> methods = method_names();
  std::vector<double> speeds_cm_s;  // empty: the scenario's
  int repetitions = -1;             // -1: the scenario's
  std::uint64_t seed = 0;           // 0: the scenario's
  unsigned threads = 0;
  std::string csv = "sweep.csv";
  std::string summary = "sweep-summary.json";
  std::string sampling = "predicted";
  bool compensate = true;
};

}  // namespace

void add_sweep_command(CLI::App& app, const CommonOptions& common) {
  auto options = std::make_shared<SweepOptionsCli>();
  CLI::App* sweep = app.add_subcommand("sweep", "Run methods x speeds x repetitions");
  sweep->add_option("--methods", options->methods, "search methods")
      ->check(CLI::IsMember(method_names()))
      ->capture_default_str();
  sweep->add_option("--speeds", options->speeds_cm_s, "base speeds, cm/s (default: scenario's)")
      ->check(CLI::Range(0.1, 20.0));
  sweep->add_option("--repetitions", options->repetitions, "runs per method and speed")
      ->check(CLI::Range(1, 1000));
  sweep->add_option("--seed", options->seed, "base seed (default: the scenario's)");
  sweep->add_option("--threads", options->threads, "worker threads (default: one per core)");
  sweep->add_option("--csv", options->csv, "CSV output, one row per fiducial per run")
      ->capture_default_str();
  sweep->add_option("--summary", options->summary, "JSON summary output")->capture_default_str();
  sweep
      ->add_option("--sampling", options->sampling,
                   "stochastic sampling covariance: predicted (eq. 6) or posterior (an ablation)")
      ->check(CLI::IsMember({"posterior", "predicted"}))
      ->capture_default_str();
  sweep->add_flag("!--no-compensation", options->compensate,
                  "command search points uncompensated (ablation of eq. 7)");
  sweep->callback([options, &common] {
    check_output_file(options->csv, "--csv");  // before the first mission, not after the last
    check_output_file(options->summary, "--summary");
    const Scenario scenario = load_scenario_option(common.scenario);
    SweepSpec spec = sweep_from_scenario(scenario);
    spec.methods.clear();
    for (const std::string& m : options->methods) {
      spec.methods.push_back(parse_method(m));
    }
    if (!options->speeds_cm_s.empty()) {
      spec.speeds.clear();
      for (const double v : options->speeds_cm_s) {
        spec.speeds.push_back(v / 100.0);
      }
    }
    if (options->repetitions > 0) {
      spec.repetitions = options->repetitions;
    }
    if (options->seed != 0) {
      spec.base_seed = options->seed;
    }
    spec.threads = options->threads;
    spec.run.sampling = options->sampling == "predicted" ? mission::SamplingCovariance::kPredicted
                                                         : mission::SamplingCovariance::kPosterior;
    spec.run.compensate_base_motion = options->compensate;
    ProgressBar bar(std::cerr, "sweep");
    const std::vector<RunResult> results = run_sweep(
        scenario, spec, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
    bar.finish();
    std::ofstream csv(options->csv);
    write_runs_csv(csv, results);
    std::ofstream summary_file(options->summary);
    JsonWriter json(summary_file);
    write_summary_json(json, summarize(results));
    if (!csv || !summary_file) {
      throw std::runtime_error("cannot write " + options->csv + " or " + options->summary);
    }
    std::cerr << "wrote " << options->csv << " and " << options->summary << '\n';
  });
}

}  // namespace fidseek::sim::cli
