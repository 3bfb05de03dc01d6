#include "firmware/run_log.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/run_record.hpp"
#include "tests/firmware/temporary_folder.hpp"
#include "tests/support/allocation_counter.hpp"

using fidseek::Vec2;
using namespace fidseek::firmware;
namespace mission = fidseek::mission;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

SCENARIO("records are single lines with every field") {
  char buffer[kMaxRecordLength];
  GIVEN("an interception event") {
    mission::MissionEvent e;
    e.kind = mission::EventKind::kIntercepted;
    e.time = 1.5;
    e.fiducial = 2;  // the third of the layout: fiducial 3 to a person
    e.position = Vec2(0.25, -0.5);
    const std::size_t n = format_event(7, e, buffer, sizeof buffer);
    CHECK(std::string(buffer, n) == "E 7 1.5 intercepted 3 -1 0 0.25 -0.5\n");
  }
  GIVEN("a fault whose message has a newline in it") {
    const std::size_t n = format_fault(3, 0.25, "arm", "bus\ngone", buffer, sizeof buffer);
    CHECK(std::string(buffer, n) == "F 3 0.25 arm bus gone\n");
  }
  GIVEN("a base command") {
    mission::BaseCommand b;
    b.drive = true;
    b.speed = 0.02;
    b.heading = 0.0;
    const std::size_t n = format_base_command(1, 0.01, b, buffer, sizeof buffer);
    CHECK(std::string(buffer, n) == "B 1 0.01 1 0.02 0\n");
  }
  GIVEN("a buffer too small for the line") {
    THEN("nothing is cut silently: the length is 0") {
      char small[8];
      CHECK(format_note(1, 0.0, "a long note that does not fit", small, sizeof small) == 0);
    }
  }
}

SCENARIO("an input record reads back bit for bit") {
  mission::MissionInputs in;
  in.time = 12.345678901234567;
  in.base.valid = true;
  in.base.position = Vec2(0.1, 1.0 / 3.0);
  in.base.heading = -0.0001;
  in.base.speed = 0.02;
  in.arm.valid = true;
  for (int j = 0; j < 7; ++j) {
    in.arm.joints(j) = 0.1 * j - 0.35;
  }
  in.sensor_level = true;
  in.request = mission::OperatorRequest::kAbort;
  REQUIRE(in.edges.push_back({12.3401, true}));
  REQUIRE(in.edges.push_back({12.3449, false}));
  char buffer[kMaxRecordLength];
  const std::size_t n = format_inputs(42, in, buffer, sizeof buffer);
  REQUIRE(n > 0);
  REQUIRE(buffer[n - 1] == '\n');

  std::uint64_t cycle = 0;
  mission::MissionInputs back;
  REQUIRE(parse_inputs(buffer, cycle, back));
  CHECK(cycle == 42);
  CHECK(back.time == in.time);
  CHECK(back.base.valid);
  CHECK(back.base.position == in.base.position);
  CHECK(back.base.heading == in.base.heading);
  CHECK(back.base.speed == in.base.speed);
  CHECK(back.arm.valid);
  CHECK(back.arm.joints == in.arm.joints);
  CHECK(back.sensor_level);
  CHECK(back.request == mission::OperatorRequest::kAbort);
  REQUIRE(back.edges.size() == 2);
  CHECK(back.edges[0].time == 12.3401);
  CHECK(back.edges[0].rising);
  CHECK(back.edges[1].time == 12.3449);
  CHECK_FALSE(back.edges[1].rising);

  THEN("a truncated line is refused") {
    buffer[n / 2] = '\0';
    CHECK_FALSE(parse_inputs(buffer, cycle, back));
  }
  THEN("formatting allocates nothing") {
    std::size_t length = 0;
    const std::size_t allocations = fidseek::test::count_allocations(
        [&] { length = format_inputs(43, in, buffer, sizeof buffer); });
    CHECK(length > 0);
    CHECK(allocations == 0);
  }
}

SCENARIO("run folders are named by UTC time and method") {
  char name[64];
  // 1700000000 s after the epoch is 2023-11-14 22:13:20 UTC.
  REQUIRE(run_folder_name(1700000000, "stochastic", name, sizeof name) > 0);
  CHECK(std::string(name) == "20231114T221320Z-stochastic");
  REQUIRE(run_folder_name(0, "spiral", name, sizeof name) > 0);
  CHECK(std::string(name) == "19700101T000000Z-spiral");
}

SCENARIO("a run killed before its end leaves an event log readable to the last event") {
  fidseek::test::TemporaryFolder tmp;
  const std::string logs = tmp.path() + "/logs/nested";
  std::string events;
  std::string folder;
  {
    RunLog log(logs, "spiral", 1700000000);
    folder = log.folder();
    events = log.events_path();
    const char* lines[] = {"N 0 0 header\n", "I 1 0.01 0\n", "E 1 0.01 run_started -1 -1 0 0 0\n"};
    for (const char* line : lines) {
      REQUIRE(log.append(line, std::strlen(line), line[0] != 'I'));
    }
    // No write_summary(): the process "dies" here.
  }
  CHECK(folder == logs + "/20231114T221320Z-spiral");
  const std::vector<std::string> lines = lines_of(read_text(events));
  REQUIRE(lines.size() == 3);
  CHECK(lines[2] == "E 1 0.01 run_started -1 -1 0 0 0");
  CHECK_FALSE(std::filesystem::exists(folder + "/summary.json"));

  THEN("a second run in the same second gets its own folder") {
    RunLog again(logs, "spiral", 1700000000);
    CHECK(again.folder() == logs + "/20231114T221320Z-spiral-2");
  }
}

SCENARIO("the summary appears complete, by rename, and no temporary file stays") {
  fidseek::test::TemporaryFolder tmp;
  RunLog log(tmp.path(), "stochastic", 1700000000);
  const std::string first = "{\"outcome\": \"aborted\"}\n";
  REQUIRE(log.write_summary(first.data(), first.size()));
  CHECK(read_text(log.summary_path()) == first);
  const std::string second = "{\"outcome\": \"finished\"}\n";
  REQUIRE(log.write_summary(second.data(), second.size()));
  CHECK(read_text(log.summary_path()) == second);
  CHECK_FALSE(std::filesystem::exists(log.summary_path() + ".tmp"));
}

SCENARIO("appending a line allocates nothing") {
  fidseek::test::TemporaryFolder tmp;
  RunLog log(tmp.path(), "stochastic", 1700000000);
  const char line[] = "I 1 0.01 0\n";
  bool ok = false;
  const std::size_t allocations =
      fidseek::test::count_allocations([&] { ok = log.append(line, sizeof line - 1, true); });
  CHECK(ok);
  CHECK(allocations == 0);
}
