// fidseek-sim report: the calibration report of firmware run folders, made from the run log
// alone (simulation/report/). One folder gives its report.md and figures; several give each
// one's report and a batch report across them (table, box plots like the paper's figure 4).
#include <sys/stat.h>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "simulation/cli/commands.hpp"
#include "simulation/experiment/report_files.hpp"
#include "simulation/report/batch_report.hpp"
#include "simulation/report/run_report.hpp"

namespace fidseek::sim::cli {

namespace {

struct ReportOptionsCli {
  std::vector<std::string> runs;
  std::string output;  // default: RUN_DIR/report for one run, out/report for several
  std::string truth;   // world-truth.txt or its folder; default: beside the run folder
  bool plots = true;
};

bool is_file(const std::string& path) {
  struct stat s {};
  return ::stat(path.c_str(), &s) == 0 && S_ISREG(s.st_mode);
}

std::string parent_of(std::string folder) {
  while (folder.size() > 1 && folder.back() == '/') {
    folder.pop_back();
  }
  const std::size_t slash = folder.find_last_of('/');
  return slash == std::string::npos ? "." : folder.substr(0, slash == 0 ? 1 : slash);
}

// The world's truth for a simulated run: --truth, else world-truth.txt in the run folder or
// in the log folder holding it (fidseek-sim serve --truth-dir = the firmware's --log-dir).
void attach_truth(const ReportOptionsCli& options, RunReportInputs& in) {
  std::vector<std::string> candidates;
  if (!options.truth.empty()) {
    candidates.push_back(is_file(options.truth) ? options.truth
                                                : options.truth + "/" + kWorldTruthFile);
  } else {
    candidates.push_back(in.log.folder + "/" + kWorldTruthFile);
    candidates.push_back(parent_of(in.log.folder) + "/" + kWorldTruthFile);
  }
  for (const std::string& path : candidates) {
    if (!is_file(path)) {
      continue;
    }
    if (!in.log.epoch_monotonic_s) {
      in.truth_source = path +
                        " is there, but the log has no CLOCK_MONOTONIC epoch note to "
                        "align it with (a firmware that did not log its epoch yet)";
      return;
    }
    WorldTruth truth;
    std::string error;
    if (!read_world_truth(path, truth, error)) {
      in.truth_source = error;
      return;
    }
    const double start = *in.log.epoch_monotonic_s;
    if (truth.poses.empty() || truth.poses.back().mono_s < start ||
        (!in.log.inputs.empty() &&
         truth.poses.front().mono_s > start + in.log.inputs.back().inputs.time)) {
      in.truth_source = path + " does not cover this run's time (another session's truth)";
      return;
    }
    in.truth = std::move(truth);
    in.truth_source = path;
    return;
  }
  in.truth_source = options.truth.empty()
                        ? "no " + std::string(kWorldTruthFile) +
                              " beside the run (a robot's run, or the simulator was not asked: "
                              "fidseek-sim serve --world --truth-dir LOG_DIR)"
                        : candidates.front() + " is not a file";
}

RunReportInputs report_one(const ReportOptionsCli& options, const std::string& folder,
                           const std::string& output, const std::string& command) {
  RunReportInputs in;
  in.log = read_run_log(folder);
  in.replay = replay_run(in.log);
  in.command = command;
  attach_truth(options, in);
  write_run_report(output, in);
  if (options.plots) {
    std::string error;
    if (!render_plots(output, error)) {
      throw std::runtime_error(error);
    }
  }
  std::cerr << "fidseek-sim report: wrote " << output << "/report.md"
            << (in.log.complete() ? "" : " (INCOMPLETE run log: " + in.log.damage.front() + ")")
            << (in.replay.ran ? "" : "; no replay: " + in.replay.not_run) << '\n';
  return in;
}

std::string last_component(std::string folder) {
  while (folder.size() > 1 && folder.back() == '/') {
    folder.pop_back();
  }
  return folder.substr(folder.find_last_of('/') + 1);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto options = std::make_shared<ReportOptionsCli>();
  CLI::App* report = app.add_subcommand(
      "report", "Calibration report of firmware run folders: report.md, PNG + SVG figures");
  report->add_option("runs", options->runs, "run folders (fidseek's <log dir>/<time>-<method>)")
      ->required()
      ->check(CLI::ExistingDirectory);
  report->add_option("--output", options->output,
                     "output folder (default: RUN_DIR/report for one run, out/report for several)");
  report->add_option("--truth", options->truth,
                     "the simulated world's truth (world-truth.txt or its folder; default: "
                     "beside the run folder)");
  report->add_flag("!--no-plots", options->plots, "skip running gnuplot (data and script only)");
  report->callback([options] {
    std::string command = "fidseek-sim report";
    for (const std::string& r : options->runs) {
      command += " " + r;
    }
    if (options->runs.size() == 1) {
      const std::string output =
          options->output.empty() ? options->runs.front() + "/report" : options->output;
      static_cast<void>(report_one(*options, options->runs.front(), output, command));
      return;
    }
    const std::string output = options->output.empty() ? "out/report" : options->output;
    BatchReportInputs batch;
    batch.command = command;
    for (const std::string& folder : options->runs) {
      try {
        const RunReportInputs in =
            report_one(*options, folder, output + "/" + last_component(folder), command);
        batch.runs.push_back(run_figures(in));
      } catch (const RunLogError& e) {
        std::cerr << "fidseek-sim report: " << e.what() << '\n';
        batch.unreadable.push_back(e.what());
      }
    }
    write_batch_report(output, batch);
    if (options->plots && !batch.runs.empty()) {
      std::string error;
      if (!render_plots(output, error, "batch.gp")) {
        throw std::runtime_error(error);
      }
    }
    std::cerr << "fidseek-sim report: wrote " << output << "/report.md (" << batch.runs.size()
              << " runs)\n";
    if (!batch.unreadable.empty()) {
      throw std::runtime_error(std::to_string(batch.unreadable.size()) +
                               " run folder(s) gave no report (listed in " + output +
                               "/report.md)");
    }
  });
}

}  // namespace fidseek::sim::cli
