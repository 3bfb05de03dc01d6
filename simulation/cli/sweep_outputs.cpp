#include "simulation/cli/sweep_outputs.hpp"

#include <cerrno>
#include <cstring>

#include "simulation/cli/output_check.hpp"

namespace fidseek::sim::cli {

StreamedFile::StreamedFile(std::string path, const char* option)
    : path_(std::move(path)), option_(option), out_(path_, std::ios::binary | std::ios::trunc) {
  if (!out_) {
    throw OutputError(std::string(option_) + " " + path_ +
                      ": cannot write: " + std::strerror(errno));
  }
}

void StreamedFile::append(const std::string& text) {
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  out_.flush();
  if (!out_) {
    throw OutputError(std::string(option_) + " " + path_ +
                      ": write failed: " + std::strerror(errno));
  }
}

RunsCsv::RunsCsv(const std::string& path, const char* option) : file_(path, option) {
  file_.append(runs_csv_header());
}

void RunsCsv::append(const RunResult& run) {
  rows_.clear();
  append_runs_csv_rows(rows_, run);
  file_.append(rows_);
}

void write_summary_file(const std::string& path, const char* option,
                        const std::vector<RunResult>& results) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  JsonWriter json(out);
  write_summary_json(json, summarize(results));
  out.flush();
  if (!out) {
    throw OutputError(std::string(option) + " " + path + ": write failed: " + std::strerror(errno));
  }
}

}  // namespace fidseek::sim::cli
