// The committed SIL run (tests/data/sil_short_stochastic: the short mission against fidseek-sim
// serve --world, stochastic at 3 cm/s, two fiducials intercepted, then an arm BULK_READ
// time-out on the loaded build machine) replays to the same events. This binary runs on x86-64
// and, in the cross builds, on aarch64 and armhf under qemu: the same inputs give the same
// events on all three.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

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
  REQUIRE(!log.empty());
  const ReplayReport r = replay_run_folder(kRun);
  THEN("every logged input before the arm's fault is stepped and the events are identical") {
    CHECK(r.method == "stochastic");
    // The log's last I line (cycle 551) is the cycle the arm fault stopped before its step.
    CHECK(r.inputs_stepped == count_lines(log, "I ") - 1);
    CHECK(r.recorded_events == count_lines(log, "E "));
    CHECK(count_lines(log, "E ") == 7);  // run_started, 2 x (approach, search_started, intercepted)
    CHECK(r.stopped_at.rfind("events.log:", 0) == 0);
    CHECK(r.stopped_at.find("F 551 ") != std::string::npos);
    INFO(r.first_difference);
    CHECK(r.events_match);
    CHECK(r.first_difference.empty());
  }
}

SCENARIO("a log whose events do not follow from its inputs is reported, with the line") {
  std::string log = read_text(kRun + "/events.log");
  // The first interception's logged x position (fiducial 1, point 1), one digit changed.
  const std::size_t at = log.find(" intercepted 1 1 0 0.29901646876458121 ");
  REQUIRE(at != std::string::npos);
  log.replace(at + 19, 4, "0.39");
  const ReplayReport r = replay_run_folder(copy_with_log("fidseek-replay-tampered", log));
  CHECK_FALSE(r.events_match);
  CHECK(r.first_difference.rfind("event 4: logged (events.log:245) E 235 ", 0) == 0);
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
