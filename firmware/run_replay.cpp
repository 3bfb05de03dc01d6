#include "firmware/run_replay.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include "algorithms/mission/fiducial_search_mission.hpp"
#include "firmware/config_file.hpp"
#include "firmware/run_record.hpp"

namespace fidseek::firmware {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ReplayError(path + ": cannot open");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Complete lines only (each with its '\n').
std::vector<std::string> complete_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end = text.find('\n'); end != std::string::npos; end = text.find('\n', start)) {
    lines.push_back(text.substr(start, end - start + 1));
    start = end + 1;
  }
  return lines;
}

// The value after `key ` in the header, e.g. "method stochastic".
std::string header_value(const std::string& header, const std::string& key,
                         const std::string& where) {
  const std::string needle = " " + key + " ";
  const std::size_t at = header.find(needle);
  if (at == std::string::npos) {
    throw ReplayError(where + ": the header has no '" + key + "'");
  }
  const std::size_t begin = at + needle.size();
  const std::size_t end = header.find_first_of(" \n", begin);
  return header.substr(begin, end - begin);
}

double header_number(const std::string& header, const std::string& key, const std::string& where) {
  const std::string text = header_value(header, key, where);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') {
    throw ReplayError(where + ": header '" + key + "' is not a number: " + text);
  }
  return value;
}

char kind_of(const std::string& line) { return line.empty() ? '\0' : line[0]; }

// The cycle field of any record ("K cycle ...").
std::uint64_t cycle_of(const std::string& line) {
  return std::strtoull(line.c_str() + 2, nullptr, 10);
}

// Index of the first line replay must not step: the first F line's cycle's I line when the
// mission did not step that cycle, or the F line itself; lines.size() without a fault.
std::size_t replay_end(const std::vector<std::string>& lines, std::size_t& fault_line) {
  fault_line = lines.size();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (kind_of(lines[i]) == 'F') {
      fault_line = i;
      break;
    }
  }
  if (fault_line == lines.size()) {
    return lines.size();
  }
  const std::uint64_t cycle = cycle_of(lines[fault_line]);
  for (std::size_t i = fault_line; i-- > 1;) {
    const char k = kind_of(lines[i]);
    if (cycle_of(lines[i]) != cycle) {
      break;
    }
    if (k == 'E' || k == 'B' || k == 'A') {
      return fault_line;  // the mission stepped this cycle before the fault
    }
    if (k == 'I') {
      return i;  // the fault came before the step
    }
  }
  return fault_line;
}

// Two E records are the same event when every field is the same, but for the position (the
// last two fields), which may differ by kPositionTolerance: it comes from the arm's forward
// kinematics through libm's cos and sin, whose last bit differs between x86-64 and armhf
// (measured: 0.46118070469092409 against ...398 m in the committed run).
constexpr double kPositionTolerance = 1e-12;  // m
// The event's time (field 2) may differ by as little: a point's arrival comes from the IK's
// joints through the same libm (measured: 6.9274016407674575 against ...583 s on armhf).
constexpr double kTimeTolerance = 1e-12;  // s
constexpr std::size_t kTimeField = 2;

bool same_event(const std::string& a, const std::string& b) {
  if (a == b) {
    return true;
  }
  std::istringstream sa(a);
  std::istringstream sb(b);
  std::vector<std::string> ta;
  std::vector<std::string> tb;
  for (std::string t; sa >> t;) {
    ta.push_back(t);
  }
  for (std::string t; sb >> t;) {
    tb.push_back(t);
  }
  if (ta.size() != tb.size() || ta.size() < 3) {
    return false;
  }
  for (std::size_t i = 0; i + 2 < ta.size(); ++i) {
    if (i == kTimeField) {
      if (!(std::abs(std::strtod(ta[i].c_str(), nullptr) - std::strtod(tb[i].c_str(), nullptr)) <=
            kTimeTolerance)) {
        return false;
      }
    } else if (ta[i] != tb[i]) {
      return false;
    }
  }
  for (std::size_t i = ta.size() - 2; i < ta.size(); ++i) {
    if (!(std::abs(std::strtod(ta[i].c_str(), nullptr) - std::strtod(tb[i].c_str(), nullptr)) <=
          kPositionTolerance)) {
      return false;
    }
  }
  return true;
}

}  // namespace

ReplayReport replay_run_folder(const std::string& folder) {
  const std::string log_path = folder + "/events.log";
  const std::vector<std::string> lines = complete_lines(read_file(log_path));
  if (lines.empty() || lines[0].rfind("N 0 0 fidseek ", 0) != 0 ||
      lines[0].find(" run log v2: ") == std::string::npos) {
    throw ReplayError(log_path +
                      ":1: not a fidseek run log v2 header (v1 logs, fiducials from 0, predate the "
                      "1-based E lines)");
  }
  const std::string where = log_path + ":1";
  const std::string& header = lines[0];

  FirmwareConfig config;
  try {
    config = load_config_file(folder + "/config.toml");
    ConfigOverrides overrides;  // what the command line had given the run
    overrides.method = header_value(header, "method", where);
    overrides.speed_m_s = header_number(header, "speed_m_s", where);
    apply_overrides(overrides, config);
  } catch (const ConfigError& e) {
    throw ReplayError(e.what());
  }
  config.mission.base_heading = header_number(header, "heading_rad", where);
  config.mission.seed = std::strtoull(header_value(header, "seed", where).c_str(), nullptr, 10);

  ReplayReport report;
  report.method = mission::to_string(config.mission.method);
  std::size_t fault_line = 0;
  const std::size_t end = replay_end(lines, fault_line);
  report.stopped_at = fault_line < lines.size()
                          ? "events.log:" + std::to_string(fault_line + 1) + " (" +
                                lines[fault_line].substr(0, lines[fault_line].size() - 1) + ")"
                          : "the end of the log";

  // Every line is read before the mission is built (its reach costs thousands of IK solves).
  struct LoggedInput {
    std::uint64_t cycle = 0;
    mission::MissionInputs inputs;
  };
  std::vector<LoggedInput> inputs;
  std::vector<std::string> recorded;
  std::vector<std::size_t> recorded_at;  // their line numbers
  for (std::size_t i = 1; i < end; ++i) {
    const std::string& line = lines[i];
    if (kind_of(line) == 'E') {
      recorded.push_back(line);
      recorded_at.push_back(i + 1);
    } else if (kind_of(line) == 'I') {
      LoggedInput logged;
      if (!parse_inputs(line.c_str(), logged.cycle, logged.inputs)) {
        throw ReplayError(log_path + ":" + std::to_string(i + 1) +
                          ": not an input record by the grammar of firmware/README.md");
      }
      inputs.push_back(logged);
    }
  }

  mission::FiducialSearchMission replay(config.mission);
  mission::MissionOutputs out;
  std::vector<std::string> replayed;
  char buffer[kMaxRecordLength];
  for (const LoggedInput& logged : inputs) {
    replay.step(logged.inputs, out);
    ++report.inputs_stepped;
    for (const mission::MissionEvent& e : out.events) {
      replayed.emplace_back(buffer, format_event(logged.cycle, e, buffer, sizeof buffer));
    }
  }
  report.recorded_events = recorded.size();
  report.replayed_events = replayed.size();
  std::size_t k = 0;
  while (k < recorded.size() && k < replayed.size() && same_event(recorded[k], replayed[k])) {
    ++k;
  }
  report.events_match = k == recorded.size() && k == replayed.size();
  if (!report.events_match) {
    std::ostringstream d;
    d << "event " << k + 1 << ": logged ";
    if (k < recorded.size()) {
      d << "(events.log:" << recorded_at[k] << ") "
        << recorded[k].substr(0, recorded[k].size() - 1);
    } else {
      d << "nothing";
    }
    d << "; replayed ";
    d << (k < replayed.size() ? replayed[k].substr(0, replayed[k].size() - 1) : "nothing");
    report.first_difference = d.str();
  }
  return report;
}

}  // namespace fidseek::firmware
