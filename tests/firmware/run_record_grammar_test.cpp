// parse_inputs() reads input records by firmware/README.md's "Record grammar" and no more: the
// lines of tests/data/run_log_grammar.txt, which the run-log checker is held to as well.
#include <catch2/catch.hpp>
#include <cstdint>
#include <fstream>
#include <string>

#include "firmware/run_record.hpp"

using fidseek::firmware::parse_inputs;
namespace mission = fidseek::mission;

SCENARIO("the reader accepts and refuses exactly the shared grammar table") {
  std::ifstream in(FIDSEEK_SOURCE_DIR "/tests/data/run_log_grammar.txt");
  REQUIRE(in);
  std::string raw;
  int records = 0;
  while (std::getline(in, raw)) {
    if (raw.empty() || raw[0] == '#') {
      continue;
    }
    const std::string record = raw.substr(2, raw.rfind(" | ") - 2) + "\n";
    std::uint64_t cycle = 0;
    mission::MissionInputs inputs;
    INFO(raw);
    CHECK(parse_inputs(record.c_str(), cycle, inputs) == (raw[0] == '+'));
    ++records;
  }
  CHECK(records >= 25);
}

SCENARIO("a hand-written input line reads back field by field") {
  const char* line =
      "I 8 2.51 1 0.5 -0.25 0 0.01 1 0 0 0 1.5707963267948966 0 0 3e-05 1 1 2 2.505 1 2.5075 0\n";
  std::uint64_t cycle = 0;
  mission::MissionInputs in;
  REQUIRE(parse_inputs(line, cycle, in));
  CHECK(cycle == 8);
  CHECK(in.time == 2.51);
  CHECK(in.base.valid);
  CHECK(in.base.position.x() == 0.5);
  CHECK(in.base.position.y() == -0.25);
  CHECK(in.base.speed == 0.01);
  CHECK(in.arm.valid);
  CHECK(in.arm.joints(3) == 1.5707963267948966);
  CHECK(in.arm.joints(6) == 3e-05);
  CHECK(in.sensor_level);
  CHECK(in.request == mission::OperatorRequest::kAbort);
  REQUIRE(in.edges.size() == 2);
  CHECK(in.edges[0].time == 2.505);
  CHECK(in.edges[0].rising);
  CHECK(in.edges[1].time == 2.5075);
  CHECK_FALSE(in.edges[1].rising);
  THEN("the same without its newline is a whole line too; with CR LF it is not") {
    const std::string bare(line, std::string(line).size() - 1);
    CHECK(parse_inputs(bare.c_str(), cycle, in));
    CHECK_FALSE(parse_inputs((bare + "\r\n").c_str(), cycle, in));
  }
}
