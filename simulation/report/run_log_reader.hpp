#pragma once
// A firmware run folder read back on the host (firmware/README.md, "Run log", documents the
// format): the header, every record of events.log, the copied config.toml and whether the run
// closed with its summary.json. Host side only: this allocates freely.
//
//   RunLogContents log = read_run_log("runs/20261212T210409Z-stochastic");   // may throw
//   if (!log.complete()) ...   // log.damage says what is missing (a killed run)
//
// What cannot be read at all throws RunLogError with a message that names the folder and, for
// a log of another format version, the version this reader needs and the one that wrote it.
// What is damaged but readable (a last line cut in half, a record that does not parse, no
// summary.json, no stop note) is kept out of the records and listed in `damage`: a killed run
// still gives a report of what it holds, marked incomplete.
//
// I lines are read by the firmware's own reader (firmware/run_record.hpp parse_inputs), so the
// replay sees the inputs bit for bit as the mission saw them.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/mission/mission_io.hpp"

namespace fidseek::sim {

// The run-log format version this reader understands (the header's "run log v2"). v1 numbered
// the E lines' fiducials from 0; v2 from 1 (0: not about a fiducial). A v1 log is refused by
// name rather than read one fiducial off.
inline constexpr int kRunLogVersion = 2;

class RunLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LogHeader {
  std::string text;              // the header note as written
  std::string firmware_version;  // "0.1.0"
  int log_version = 0;
  std::string method;
  double speed_m_s = 0.0;
  double heading_rad = 0.0;
  std::uint64_t seed = 0;
  double rate_hz = 0.0;
  double start_heading_rad = 0.0;
};

struct LoggedInput {
  std::uint64_t cycle = 0;
  mission::MissionInputs inputs;
  // False for a cycle whose inputs were logged but not stepped (a device fault read in that
  // cycle: its F line follows the I line directly, README "Replay").
  bool stepped = true;
};

struct LoggedEvent {
  std::uint64_t cycle = 0;
  int line = 0;  // in events.log, from 1
  double time = 0.0;
  std::string kind;   // mission::to_string(EventKind)
  int fiducial = -1;  // index from 0, -1 = none (the log's E line numbers them from 1)
  int point = -1;
  int code = 0;
  Vec2 position = Vec2::Zero();
};

struct LoggedFault {
  std::uint64_t cycle = 0;
  double time = 0.0;
  std::string device;
  std::string message;
};

struct LoggedNote {
  std::uint64_t cycle = 0;
  double time = 0.0;
  std::string text;
};

struct LoggedBaseCommand {
  std::uint64_t cycle = 0;
  double time = 0.0;
  bool drive = false;
  double speed = 0.0;
  double heading = 0.0;
};

// A P line: the loop's running statistics since the run's start (s).
struct LoggedLoopStatistics {
  std::uint64_t cycle = 0;
  double time = 0.0;
  std::uint64_t cycles = 0;
  double period_mean = 0.0;
  double period_min = 0.0;
  double period_max = 0.0;
  double jitter_rms = 0.0;
  double jitter_max = 0.0;
  double latency_mean = 0.0;
  double latency_max = 0.0;
  double work_mean = 0.0;
  double work_max = 0.0;
  std::uint64_t overruns = 0;
};

struct RunLogContents {
  std::string folder;
  std::string name;  // the folder's last component, e.g. 20261212T210409Z-stochastic
  LogHeader header;
  std::vector<LoggedInput> inputs;
  std::vector<LoggedEvent> events;
  std::vector<LoggedFault> faults;
  std::vector<LoggedNote> notes;
  std::vector<LoggedBaseCommand> base_commands;
  std::vector<LoggedLoopStatistics> loop_statistics;
  std::size_t arm_commands = 0;
  std::size_t lines = 0;  // complete lines read
  // "mission clock epoch CLOCK_MONOTONIC <s> s" (an added note: earlier v1 logs lack it).
  std::optional<double> epoch_monotonic_s;
  std::optional<std::string> config_text;  // config.toml, if the folder has it
  bool has_summary = false;
  std::vector<std::string> damage;  // why the log is incomplete; empty: complete

  [[nodiscard]] bool complete() const { return damage.empty(); }
  // The stop note "stop (<outcome>): ..." of the safe stop, or "" when there is none.
  [[nodiscard]] std::string stop_note() const;
  // The outcome named by the stop note ("finished", "device-fault", ...), or "" when none.
  [[nodiscard]] std::string outcome() const;
};

// Reads `folder`. Throws RunLogError (see the top).
[[nodiscard]] RunLogContents read_run_log(const std::string& folder);

// Reads the header note's text ("fidseek 0.1.0 run log v2: method ..."). Throws RunLogError
// naming `where` when it is not a header this reader knows.
[[nodiscard]] LogHeader parse_header(const std::string& text, const std::string& where);

}  // namespace fidseek::sim
