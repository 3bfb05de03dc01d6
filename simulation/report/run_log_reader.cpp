#include "simulation/report/run_log_reader.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "algorithms/common/version.hpp"
#include "firmware/run_record.hpp"

namespace fidseek::sim {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  while (begin <= line.size()) {
    std::size_t end = line.find(' ', begin);
    if (end == std::string::npos) {
      end = line.size();
    }
    fields.push_back(line.substr(begin, end - begin));
    begin = end + 1;
  }
  return fields;
}

bool to_double(const std::string& token, double& out) {
  if (token.empty()) {
    return false;
  }
  char* end = nullptr;
  out = std::strtod(token.c_str(), &end);
  return *end == '\0';
}

bool to_count(const std::string& token, std::uint64_t& out) {
  if (token.empty() || token[0] == '-') {
    return false;
  }
  char* end = nullptr;
  out = std::strtoull(token.c_str(), &end, 10);
  return *end == '\0';
}

bool to_int(const std::string& token, int& out) {
  if (token.empty()) {
    return false;
  }
  char* end = nullptr;
  out = static_cast<int>(std::strtol(token.c_str(), &end, 10));
  return *end == '\0';
}

// The text after the third field ("N cycle time text..."), or the message after the fourth.
std::string rest_after(const std::string& line, int fields) {
  std::size_t at = 0;
  for (int k = 0; k < fields && at != std::string::npos; ++k) {
    at = line.find(' ', at);
    if (at != std::string::npos) {
      ++at;
    }
  }
  return at == std::string::npos ? std::string() : line.substr(at);
}

std::string read_file(const std::string& path, bool& found) {
  std::ifstream in(path, std::ios::binary);
  found = static_cast<bool>(in);
  std::stringstream text;
  if (found) {
    text << in.rdbuf();
  }
  return text.str();
}

std::string supported_versions() {
  return std::string("this fidseek-sim ") + version_string() + " reads run log v" +
         std::to_string(kRunLogVersion);
}

// One record (not the header); false when it does not parse.
bool parse_record(const std::string& line, int number, RunLogContents& log) {
  const std::vector<std::string> f = split(line);
  if (f.size() < 3 || f[0].size() != 1) {
    return false;
  }
  std::uint64_t cycle = 0;
  double time = 0.0;
  if (!to_count(f[1], cycle) || !to_double(f[2], time)) {
    return false;
  }
  switch (f[0][0]) {
    case 'I': {
      LoggedInput input;
      if (!firmware::parse_inputs(line.c_str(), input.cycle, input.inputs)) {
        return false;
      }
      log.inputs.push_back(input);
      return true;
    }
    case 'E': {
      LoggedEvent e;
      e.cycle = cycle;
      e.line = number;
      e.time = time;
      double x = 0.0;
      double y = 0.0;
      int logged = 0;  // the log numbers fiducials from 1, 0 = none (firmware/README.md)
      if (f.size() != 9 || !to_int(f[4], logged) || logged < 0 || !to_int(f[5], e.point) ||
          !to_int(f[6], e.code) || !to_double(f[7], x) || !to_double(f[8], y)) {
        return false;
      }
      e.fiducial = logged - 1;
      e.kind = f[3];
      e.position = Vec2(x, y);
      log.events.push_back(e);
      return true;
    }
    case 'F': {
      if (f.size() < 4) {
        return false;
      }
      log.faults.push_back({cycle, time, f[3], rest_after(line, 4)});
      return true;
    }
    case 'N':
      log.notes.push_back({cycle, time, rest_after(line, 3)});
      return true;
    case 'B': {
      LoggedBaseCommand b;
      int drive = 0;
      if (f.size() != 6 || !to_int(f[3], drive) || !to_double(f[4], b.speed) ||
          !to_double(f[5], b.heading)) {
        return false;
      }
      b.cycle = cycle;
      b.time = time;
      b.drive = drive == 1;
      log.base_commands.push_back(b);
      return true;
    }
    case 'A': {
      double v = 0.0;
      if (f.size() != 17) {
        return false;
      }
      for (std::size_t k = 3; k < f.size(); ++k) {
        if (!to_double(f[k], v)) {
          return false;
        }
      }
      ++log.arm_commands;
      return true;
    }
    case 'P': {
      LoggedLoopStatistics p;
      p.cycle = cycle;
      p.time = time;
      if (f.size() != 14 || !to_count(f[3], p.cycles) || !to_double(f[4], p.period_mean) ||
          !to_double(f[5], p.period_min) || !to_double(f[6], p.period_max) ||
          !to_double(f[7], p.jitter_rms) || !to_double(f[8], p.jitter_max) ||
          !to_double(f[9], p.latency_mean) || !to_double(f[10], p.latency_max) ||
          !to_double(f[11], p.work_mean) || !to_double(f[12], p.work_max) ||
          !to_count(f[13], p.overruns)) {
        return false;
      }
      log.loop_statistics.push_back(p);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace

LogHeader parse_header(const std::string& text, const std::string& where) {
  const std::vector<std::string> f = split(text);
  // fidseek <version> run log v<N>: key value ...
  if (f.size() < 5 || f[0] != "fidseek" || f[2] != "run" || f[3] != "log" || f[4].size() < 3 ||
      f[4][0] != 'v' || f[4].back() != ':') {
    throw RunLogError(where + ": line 1 is not a fidseek run log header ('" + text.substr(0, 80) +
                      "'); " + supported_versions() +
                      ", whose first line is 'N 0 0 fidseek <version> run log v2: ...'");
  }
  LogHeader h;
  h.text = text;
  h.firmware_version = f[1];
  if (!to_int(f[4].substr(1, f[4].size() - 2), h.log_version)) {
    throw RunLogError(where + ": header names log version '" + f[4] + "'; " + supported_versions());
  }
  if (h.log_version != kRunLogVersion) {
    throw RunLogError(where + ": run log v" + std::to_string(h.log_version) +
                      " (written by fidseek " + h.firmware_version + "); " + supported_versions() +
                      ": report it with the fidseek-sim of fidseek " + h.firmware_version +
                      (h.log_version > kRunLogVersion ? " or later" : ""));
  }
  bool have[6] = {};
  for (std::size_t k = 5; k + 1 < f.size(); k += 2) {
    const std::string& key = f[k];
    const std::string& value = f[k + 1];
    bool ok = true;
    if (key == "method") {
      h.method = value;
      have[0] = true;
    } else if (key == "speed_m_s") {
      ok = to_double(value, h.speed_m_s);
      have[1] = true;
    } else if (key == "heading_rad") {
      ok = to_double(value, h.heading_rad);
      have[2] = true;
    } else if (key == "seed") {
      ok = to_count(value, h.seed);
      have[3] = true;
    } else if (key == "rate_hz") {
      ok = to_double(value, h.rate_hz);
      have[4] = true;
    } else if (key == "start_heading_rad") {
      ok = to_double(value, h.start_heading_rad);
      have[5] = true;
    }
    if (!ok) {
      std::string message = where;
      message += ": header key '" + key;
      message += "' has value '" + value;
      message += "', expected a number";
      throw RunLogError(message);
    }
  }
  static const char* const kKeys[] = {"method", "speed_m_s", "heading_rad",
                                      "seed",   "rate_hz",   "start_heading_rad"};
  for (int k = 0; k < 6; ++k) {
    if (!have[k]) {
      throw RunLogError(where + ": the run log v2 header lacks '" + kKeys[k] + "'");
    }
  }
  return h;
}

std::string RunLogContents::stop_note() const {
  for (const LoggedNote& n : notes) {
    if (n.text.rfind("stop (", 0) == 0) {
      return n.text;
    }
  }
  return "";
}

std::string RunLogContents::outcome() const {
  const std::string note = stop_note();
  const std::size_t close = note.find(')');
  return note.empty() || close == std::string::npos ? "" : note.substr(6, close - 6);
}

RunLogContents read_run_log(const std::string& folder) {
  RunLogContents log;
  log.folder = folder;
  std::string trimmed = folder;
  while (trimmed.size() > 1 && trimmed.back() == '/') {
    trimmed.pop_back();
  }
  log.name = trimmed.substr(trimmed.find_last_of('/') + 1);
  const std::string events_path = trimmed + "/events.log";
  bool found = false;
  const std::string text = read_file(events_path, found);
  if (!found) {
    throw RunLogError(folder + ": no events.log (is this a fidseek run folder?)");
  }
  if (text.empty()) {
    throw RunLogError(events_path + ": empty (the run was stopped before its header)");
  }
  std::size_t begin = 0;
  int number = 0;
  std::uint64_t previous_cycle = 0;
  char previous_kind = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      log.damage.push_back("events.log ends inside a line (" + std::to_string(text.size() - begin) +
                           " bytes of a record cut off at line " + std::to_string(number + 1) +
                           "): the run was stopped while writing");
      break;
    }
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++number;
    if (number == 1) {
      if (line.rfind("N 0 0 ", 0) != 0) {
        throw RunLogError(events_path + ": line 1 is not a fidseek run log header ('" +
                          line.substr(0, 80) + "'); " + supported_versions());
      }
      log.header = parse_header(line.substr(6), events_path);
      continue;
    }
    if (!parse_record(line, number, log)) {
      log.damage.push_back("events.log:" + std::to_string(number) + ": not a v2 record ('" +
                           line.substr(0, 60) + "'), left out");
      continue;
    }
    ++log.lines;
    const char kind = line[0];
    // README "Replay": an F line straight after its cycle's I line means a fault read in that
    // cycle, before the mission step.
    if (kind == 'F' && previous_kind == 'I' && previous_cycle == log.faults.back().cycle) {
      log.inputs.back().stepped = false;
    }
    if (kind == 'N' &&
        log.notes.back().text.rfind("mission clock epoch CLOCK_MONOTONIC ", 0) == 0) {
      double epoch = 0.0;
      const std::vector<std::string> f = split(log.notes.back().text);
      if (f.size() == 6 && to_double(f[4], epoch)) {
        log.epoch_monotonic_s = epoch;
      }
    }
    previous_kind = kind;
    previous_cycle = kind == 'I' ? log.inputs.back().cycle : previous_cycle;
  }
  bool config_found = false;
  const std::string config = read_file(trimmed + "/config.toml", config_found);
  if (config_found) {
    log.config_text = config;
  }
  bool summary_found = false;
  static_cast<void>(read_file(trimmed + "/summary.json", summary_found));
  log.has_summary = summary_found;
  if (!summary_found) {
    log.damage.push_back("no summary.json: the run did not close (killed, or the power was cut)");
  }
  if (log.stop_note().empty()) {
    log.damage.push_back("no stop note: the log ends before the safe stop");
  }
  return log;
}

}  // namespace fidseek::sim
