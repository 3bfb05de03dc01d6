#pragma once
// The report over several runs (a field session): a table with a row per run, runs.csv with a
// row per fiducial per run, and box plots across runs like the paper's figure 4 (intercepted
// fiducials per run, t_i and e_i per intercepted fiducial), one box per method. Each run's own
// report goes into a sub-folder named after the run.

#include <string>
#include <vector>

#include "simulation/report/run_report.hpp"

namespace fidseek::sim {

struct BatchReportInputs {
  std::vector<RunFigures> runs;
  std::vector<std::string> unreadable;  // "folder: why" for runs that gave no report
  std::string command;
};

// Writes runs.csv, batch-*.dat, batch.gp and report.md into `folder`. Throws
// std::runtime_error naming a file it cannot write. render_plots(folder, error, "batch.gp").
void write_batch_report(const std::string& folder, const BatchReportInputs& in);

}  // namespace fidseek::sim
