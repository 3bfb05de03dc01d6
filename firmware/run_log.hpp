#pragma once
// One run's log folder, <log dir>/<UTC timestamp>-<method>/ (e.g. 20261212T210409Z-stochastic):
//
//   events.log    append-only: the records of run_record.hpp, one write(2) per line
//   config.toml   the configuration file the run started from (copied at start-up)
//   summary.json  written once at the end, atomically: summary.json.tmp, fsync, rename, fsync
//                 of the folder. It exists complete or not at all.
//
// Durability, and why not O_DSYNC: the file is opened O_APPEND and every line goes out in one
// write(2), so a crash or kill of the firmware loses nothing already written (the kernel holds
// it) and never leaves half a line from a concurrent writer. Events and faults (a few per
// fiducial) are followed by fdatasync() at once, so a power cut keeps the log up to the last
// event. Input records (one per 10 ms cycle) are not synced one by one: O_DSYNC would make each
// of them a synchronous write to the SD card / eMMC, milliseconds each, inside a 10 ms period.
// They reach the medium with the next event's fdatasync (which flushes the whole file) or the
// kernel's writeback; a power cut can lose at most the inputs since the last event.
//
// append() and its formatting never allocate; opening the folder does (start-up only).

#include <cstddef>
#include <ctime>
#include <string>

#include "firmware/record_sink.hpp"

namespace fidseek::firmware {

// "20261212T210409Z-stochastic" for `utc` and `method`; snprintf-like return.
std::size_t run_folder_name(std::time_t utc, const char* method, char* buffer, std::size_t size);

class RunLog final : public RecordSink {
 public:
  // Creates the log dir if needed and a fresh run folder in it (a "-2", "-3", ... suffix when
  // the name is taken), opens events.log. Throws std::runtime_error naming the path.
  RunLog(const std::string& log_dir, const char* method, std::time_t utc_now);
  ~RunLog() override;
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  [[nodiscard]] const std::string& folder() const { return folder_; }
  [[nodiscard]] std::string events_path() const { return folder_ + "/events.log"; }
  [[nodiscard]] std::string summary_path() const { return folder_ + "/summary.json"; }

  // One line (with its '\n') in one write(2); `durable` adds fdatasync. False on a write error
  // (counted; the run goes on: losing the log must not stop the robot unsafely).
  [[nodiscard]] bool append(const char* line, std::size_t length, bool durable);
  [[nodiscard]] bool write(const char* line, std::size_t length, bool durable) override {
    return append(line, length, durable);
  }
  // Copies the configuration file into the folder (start-up). False if it cannot be read.
  [[nodiscard]] bool copy_config(const std::string& config_path);
  // Writes summary.json atomically (see the top). False with errno-based message on failure.
  [[nodiscard]] bool write_summary(const char* text, std::size_t length);

  [[nodiscard]] std::size_t write_failures() const { return write_failures_; }
  [[nodiscard]] const char* last_error() const { return error_; }

 private:
  void set_error(const char* what, int error_number);

  std::string folder_;
  int fd_ = -1;
  std::size_t write_failures_ = 0;
  char error_[256] = {};
};

}  // namespace fidseek::firmware
