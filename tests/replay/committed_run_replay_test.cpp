// The committed SIL run (tests/data/sil_short_stochastic: the short mission against fidseek-sim
// serve --world, stochastic at 3 cm/s, run to completion; tests/data/README.md says how it was
// recorded) replays to the same events. This binary runs on x86-64 and, in the cross builds, on
// aarch64 and armhf under qemu: the same inputs give the same events on all three. Every
// expected count, line and cycle is read from the committed files here, not written down, so a
// new recording needs no edit of this test.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/run_replay.hpp"

using fidseek::firmware::replay_run_folder;
using fidseek::firmware::ReplayError;
using fidseek::firmware::ReplayReport;

namespace {

const std::string kRun = FIDSEEK_SOURCE_DIR "/tests/data/sil_short_stochastic";

std::string read_text(const std::string& path) {
  // Through a stringstream: GCC 12 at -O3 flags istreambuf_iterator's inlined streambuf
  // pointers as a potential null dereference (a false positive, -Werror here).
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Lines of `text` starting with `prefix`, counted without the replay code.
std::size_t count_lines(const std::string& text, const std::string& prefix) {
  std::size_t n = text.rfind(prefix, 0) == 0 ? 1 : 0;
  for (std::size_t at = text.find("\n" + prefix); at != std::string::npos;
       at = text.find("\n" + prefix, at + 1)) {
    ++n;
  }
  return n;
}

// The lines of `text`, without their newlines.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return lines;
}

// The whitespace-separated words of `line`.
std::vector<std::string> words_of(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) {
    words.push_back(w);
  }
  return words;
}

// The word after `key` in the header line (N 0 0 ... method stochastic speed_m_s ...).
std::string header_word(const std::string& header, const std::string& key) {
  const std::vector<std::string> words = words_of(header);
  const auto at = std::find(words.begin(), words.end(), key);
  return at != words.end() && at + 1 != words.end() ? *(at + 1) : std::string();
}

// A scratch copy of the committed run with events.log replaced.
std::string copy_with_log(const std::string& name, const std::string& log) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kRun + "/config.toml", dir / "config.toml");
  std::ofstream(dir / "events.log", std::ios::binary) << log;
  return dir.string();
}

}  // namespace

SCENARIO("the committed SIL run replays through the unchanged mission to the same events") {
  const std::string log = read_text(kRun + "/events.log");
  const std::string summary = read_text(kRun + "/summary.json");
  REQUIRE(!log.empty());
  const std::vector<std::string> lines = lines_of(log);
  REQUIRE(lines.front().rfind("N 0 0 ", 0) == 0);
  GIVEN("a recording of a whole mission: completed, no fault record") {
    REQUIRE(summary.find("\"completed\": true") != std::string::npos);
    REQUIRE(count_lines(log, "F ") == 0);
    const ReplayReport r = replay_run_folder(kRun);
    THEN("every logged input is stepped and the events are identical") {
      CHECK(r.method == header_word(lines.front(), "method"));
      CHECK(r.inputs_stepped == count_lines(log, "I "));
      CHECK(r.recorded_events == count_lines(log, "E "));
      CHECK(r.replayed_events == r.recorded_events);
      CHECK(r.stopped_at == "the end of the log");
      INFO(r.first_difference);
      CHECK(r.events_match);
      CHECK(r.first_difference.empty());
    }
    THEN("the log's interceptions are the summary's count, at least one") {
      std::size_t intercepted = 0;
      for (const std::string& line : lines) {
        const std::vector<std::string> w = words_of(line);
        intercepted += w.size() > 3 && w[0] == "E" && w[3] == "intercepted" ? 1 : 0;
      }
      CHECK(intercepted > 0);
      CHECK(summary.find("\"intercepted\": " + std::to_string(intercepted) + ",") !=
            std::string::npos);
    }
  }
}

SCENARIO("a log whose events do not follow from its inputs is reported, with the line") {
  const std::string log = read_text(kRun + "/events.log");
  std::vector<std::string> lines = lines_of(log);
  // The first interception (E CYCLE TIME intercepted FIDUCIAL POINT CODE X Y): its x position
  // moved by 0.1 m, far outside the replay's 1 pm tolerance.
  std::size_t line_number = 0;
  std::size_t event_number = 0;
  std::string cycle;
  for (std::size_t i = 0; i < lines.size() && line_number == 0; ++i) {
    const std::vector<std::string> w = words_of(lines[i]);
    if (w.empty() || w[0] != "E") {
      continue;
    }
    ++event_number;
    if (w.size() == 9 && w[3] == "intercepted") {
      line_number = i + 1;
      cycle = w[1];
      std::ostringstream tampered;
      tampered << w[0];
      for (std::size_t k = 1; k < w.size(); ++k) {
        tampered << ' ' << (k == 7 ? std::to_string(std::stod(w[k]) + 0.1) : w[k]);
      }
      lines[i] = tampered.str();
    }
  }
  REQUIRE(line_number > 0);
  std::string changed;
  for (const std::string& line : lines) {
    changed += line + "\n";
  }
  const ReplayReport r = replay_run_folder(copy_with_log("fidseek-replay-tampered", changed));
  CHECK_FALSE(r.events_match);
  const std::string expected = "event " + std::to_string(event_number) +
                               ": logged (events.log:" + std::to_string(line_number) + ") E " +
                               cycle + " ";
  INFO(r.first_difference);
  CHECK(r.first_difference.rfind(expected, 0) == 0);
}

SCENARIO("a folder that is not a run log is refused by name") {
  CHECK_THROWS_AS(replay_run_folder(kRun + "/no-such-folder"), ReplayError);
  const std::string bad =
      copy_with_log("fidseek-replay-bad-input", read_text(kRun + "/events.log").substr(0, 200) +
                                                    "\nI 2.5 1 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0 0\n");
  try {
    static_cast<void>(replay_run_folder(bad));
    FAIL("a malformed input line was replayed");
  } catch (const ReplayError& e) {
    CHECK(std::string(e.what()).find("events.log:") != std::string::npos);
  }
}
