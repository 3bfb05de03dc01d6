#pragma once
// The paper's experiment as files: box plots like figure 4 (intercepted fiducials and search
// time against speed, both methods side by side), the retiming convergence of figure 3(c), and
// a markdown report that puts our figures beside the paper's. Plots are drawn by gnuplot from
// data files and a script written next to them, so anyone can re-plot or restyle them.

#include <string>
#include <vector>

#include "simulation/experiment/report_files.hpp"
#include "simulation/experiment/results.hpp"

namespace fidseek::sim {

struct PaperReportInputs {
  std::string scenario_name;
  std::vector<RunResult> results;
  SweepSummary summary;
  double wall_seconds = 0.0;  // how long the sweep took
  unsigned threads = 0;
  std::string command;          // the command line that produced it
  int planning_iterations = 5;  // n_i of alg. 2 ([search] planning_iterations)
};

// Writes into `folder` (created if needed): runs.csv, summary.json, fig4-*.dat,
// fig3c-convergence.dat, plots.gp, report.md. Throws std::runtime_error naming a file it
// cannot write.
void write_paper_files(const std::string& folder, const PaperReportInputs& inputs);

// render_plots(folder, error) of report_files.hpp draws them (PNG and SVG of each figure).

}  // namespace fidseek::sim
