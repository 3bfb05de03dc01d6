#pragma once
// The calibration report of one run folder: report.md with PNG + SVG figures drawn by gnuplot
// from data files written beside them (anyone can re-plot them: `gnuplot plots.gp`).
//
//   topdown.{png,svg}   the base's path (odometry, the filter's belief and, for a simulated run,
//                       the truth), the belief's 2-sigma ellipse at each plan, each fiducial's
//                       nominal (and true) position, every planned and compensated point in
//                       execution order, where the sensor fired
//   searches.{png,svg}  one panel per fiducial: its plans' points in order, the hit, the
//                       2-sigma region eq. 6 sampled (the base belief's ellipse about p_i)
//   timing.{png,svg}    the loop's period per cycle and its jitter histogram
//
// Data files (one header comment line each, columns named there): path.dat, truth-path.dat,
// plans.dat, points.dat, hits.dat, foreign.dat, fiducials.dat, timing.dat, jitter.dat.

#include <optional>
#include <string>
#include <vector>

#include "simulation/report/log_replay.hpp"
#include "simulation/report/run_log_reader.hpp"
#include "simulation/report/world_truth.hpp"

namespace fidseek::sim {

// One fiducial's line in the report (and in a batch's runs.csv).
struct FiducialLine {
  int index = 0;
  Vec2 nominal = Vec2::Zero();
  std::string state;         // intercepted, missed, pending, ... (mission names)
  double search_time = 0.0;  // t_i, s (intercepted only)
  double error = 0.0;        // e_i, m (intercepted only)
  int points_tried = 0;
  int plans = 0;
  std::optional<Vec2> true_position;  // simulated run with truth
};

// What a run adds up to: the lines of its report's tables and what a batch compares.
struct RunFigures {
  std::string name;
  std::string method;
  double speed_m_s = 0.0;
  bool complete = false;
  std::string outcome;  // from the stop note; "" for a killed run
  double duration_s = 0.0;
  std::vector<FiducialLine> fiducials;
  int intercepted = 0;
  double mean_search_time = 0.0;  // over intercepted fiducials
  double worst_search_time = 0.0;
  double mean_error = 0.0;
  double worst_error = 0.0;
};

struct RunReportInputs {
  RunLogContents log;
  ReplayResult replay;
  std::optional<WorldTruth> truth;
  std::string truth_source;  // its path, or why there is none
  std::string command;       // the command line that produced it
};

[[nodiscard]] RunFigures run_figures(const RunReportInputs& in);

// Writes the data files, plots.gp and report.md into `folder` (created if needed). Throws
// std::runtime_error naming a file it cannot write. render_plots() draws the figures.
void write_run_report(const std::string& folder, const RunReportInputs& in);

}  // namespace fidseek::sim
