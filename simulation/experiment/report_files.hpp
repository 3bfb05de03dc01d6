#pragma once
// What every report of the simulator shares (the paper's experiment, a run log's calibration
// report): output folders, files that fail loudly, fixed-point numbers for markdown tables, and
// gnuplot run on a script written beside its data.

#include <fstream>
#include <string>

namespace fidseek::sim {

// mkdir -p. Throws std::runtime_error naming the part it cannot create.
void make_folder(const std::string& folder);

// An output file, or std::runtime_error naming the path.
[[nodiscard]] std::ofstream open_file(const std::string& path);

// `v` with `digits` decimals ("%.*f").
[[nodiscard]] std::string fixed(double v, int digits);

// Runs gnuplot on folder/`script` (PNG and SVG of each figure), its messages into
// folder/gnuplot.log. Returns false and fills `error` when gnuplot is missing or fails.
[[nodiscard]] bool render_plots(const std::string& folder, std::string& error,
                                const std::string& script = "plots.gp");

}  // namespace fidseek::sim
