#pragma once
// A sweep's output files, shared by `sweep` and `merge` so a merged sweep writes the unsharded
// one's bytes: the runs CSV streamed run by run (each run's rows written and flushed at once, so
// a killed sweep keeps whole rows), the shard file beside it, and the JSON summary.

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "simulation/experiment/results.hpp"
#include "simulation/experiment/sweep.hpp"

namespace fidseek::sim::cli {

// A text file written in whole pieces, each flushed to the kernel before append returns.
// Throws OutputError naming the option, the path and the system's reason.
class StreamedFile {
 public:
  StreamedFile(std::string path, const char* option);
  void append(const std::string& text);

 private:
  std::string path_;
  const char* option_;
  std::ofstream out_;
};

// The runs CSV: header at once, then append(run) per run in job order.
class RunsCsv {
 public:
  RunsCsv(const std::string& path, const char* option);
  void append(const RunResult& run);

 private:
  StreamedFile file_;
  std::string rows_;
};

// The summary JSON of `results` (summarize + write_summary_json) into `path`.
void write_summary_file(const std::string& path, const char* option,
                        const std::vector<RunResult>& results);

}  // namespace fidseek::sim::cli
