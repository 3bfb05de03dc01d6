// fidseek-sim tilt: the 6DOF study (simulation/experiment/tilt_study.hpp): every method in the
// tilted world and on a ladder of tube tilt, with its report, CSVs and figures.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "simulation/cli/commands.hpp"
#include "simulation/cli/output_check.hpp"
#include "simulation/cli/readable_range.hpp"
#include "simulation/experiment/tilt_study.hpp"

namespace fidseek::sim::cli {

namespace {

struct TiltOptionsCli {
  std::string scenario = "simulation/scenarios/tilted.toml";
  std::string output = "out/tilt";
  TiltStudyOptions study;
};

}  // namespace

void add_tilt_study_options(CLI::App& command, TiltStudyOptions& study, const std::string& prefix) {
  const std::string lead = prefix.empty() ? "" : "6DOF study: ";
  command
      .add_option("--" + prefix + "repetitions", study.repetitions,
                  lead + "runs per method and speed in the tilted world")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  command
      .add_option("--" + prefix + "ladder-repetitions", study.ladder_repetitions,
                  lead + "runs per method, speed and rung of the tilt ladder")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  command
      .add_option("--" + prefix + "sigmas", study.sigmas_deg,
                  lead + "the ladder's tube tilts (deg per axis)")
      ->check(readable_range(0.0, 20.0, "deg"));
  command
      .add_option("--" + prefix + "surveyed-scenario", study.surveyed_scenario,
                  lead + "the tilted world with the tubes' leans surveyed (\"\" to leave it out)")
      ->capture_default_str();
}

std::optional<Scenario> load_surveyed(const TiltStudyOptions& study) {
  if (study.surveyed_scenario.empty()) {
    return std::nullopt;
  }
  return load_scenario(study.surveyed_scenario);
}

void add_tilt_command(CLI::App& app) {
  auto options = std::make_shared<TiltOptionsCli>();
  CLI::App* tilt = app.add_subcommand(
      "tilt", "Every method in the tilted world and against tube tilt: the 6DOF study");
  tilt->add_option("--tilted-scenario", options->scenario, "the tilted world")
      ->capture_default_str();
  tilt->add_option("--output", options->output, "output folder")->capture_default_str();
  add_tilt_study_options(*tilt, options->study, "");
  tilt->add_option("--threads", options->study.threads, "worker threads (default: one per core)");
  tilt->add_flag("!--no-plots", options->study.plots, "skip running gnuplot");
  tilt->callback([options] {
    check_output_folder(options->output, "--output");
    const Scenario tilted = load_scenario(options->scenario);
    const std::optional<Scenario> surveyed = load_surveyed(options->study);
    const TiltStudy study = run_tilt_study(tilted, options->study, surveyed ? &*surveyed : nullptr);
    write_tilt_study(options->output, tilted, study, options->study, "fidseek-sim tilt");
    std::cerr << "wrote " << options->output << "/report.md\n";
  });
}

}  // namespace fidseek::sim::cli
