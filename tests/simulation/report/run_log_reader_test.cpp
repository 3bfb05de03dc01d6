// The run-log reader of fidseek-sim report: what a header says, which version it refuses and
// how, what a killed run's folder still gives, and the world truth's time lookup. Logs are
// written here by hand in the format of firmware/README.md ("Record format (v1)").
#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include "simulation/report/run_log_reader.hpp"
#include "simulation/report/world_truth.hpp"
#include "tests/firmware/temporary_folder.hpp"

namespace fidseek::sim {
namespace {

using Catch::Contains;

const char* const kHeader =
    "N 0 0 fidseek 0.1.0 run log v2: method spiral speed_m_s 0.025000000000000001 heading_rad 0 "
    "seed 9 rate_hz 100 start_heading_rad 0 config config.toml\n";
// One I line: base valid at (0.125, 0.5), heading 0, speed 0.03; arm valid, joints 0; sensor
// off, no request, one edge at 0.015 s rising.
const char* const kInput1 =
    "I 1 0.01 1 0.125 0.5 0 0.029999999999999999 1 0 0 0 0 0 0 0 0 0 1 0.014999999999999999 1\n";
const char* const kInput2 = "I 2 0.02 1 0.25 0.5 0 0.03 1 0 0 0 0 0 0 0 0 0 0\n";

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

SCENARIO("a run log v2 header gives the run's command-line values") {
  GIVEN("the header the firmware writes") {
    const LogHeader h =
        parse_header(std::string(kHeader).substr(6, std::string(kHeader).size() - 7), "events.log");
    THEN("each value is read back") {
      CHECK(h.firmware_version == "0.1.0");
      CHECK(h.log_version == 2);
      CHECK(h.method == "spiral");
      CHECK(h.speed_m_s == 0.025);
      CHECK(h.seed == 9);
      CHECK(h.rate_hz == 100.0);
    }
  }
}

SCENARIO("a log of another format version is refused with the version it needs") {
  WHEN("the header says run log v3, written by fidseek 0.9.0") {
    THEN("the message names both versions and what to use") {
      CHECK_THROWS_WITH(parse_header("fidseek 0.9.0 run log v3: method spiral", "r/events.log"),
                        Contains("r/events.log: run log v3 (written by fidseek 0.9.0)") &&
                            Contains("reads run log v2") &&
                            Contains("report it with the fidseek-sim of fidseek 0.9.0 or later"));
    }
  }
  WHEN("the first line is no header at all") {
    test::TemporaryFolder folder;
    write(folder.path() + "/events.log", kInput1);
    THEN("the folder is refused, naming line 1 and the format it reads") {
      CHECK_THROWS_AS(read_run_log(folder.path()), RunLogError);
      CHECK_THROWS_WITH(
          read_run_log(folder.path()),
          Contains("line 1 is not a fidseek run log header") && Contains("reads run log v2"));
    }
  }
  WHEN("the folder has no events.log") {
    test::TemporaryFolder folder;
    THEN("it says so") {
      CHECK_THROWS_WITH(read_run_log(folder.path()), Contains("no events.log"));
    }
  }
}

SCENARIO("a complete run folder reads as complete, with every record") {
  GIVEN("header, epoch note, two cycles, an event, the stop note and a summary") {
    test::TemporaryFolder folder;
    write(folder.path() + "/events.log",
          std::string(kHeader) + "N 0 0 mission clock epoch CLOCK_MONOTONIC 1234.500000000 s\n" +
              kInput1 + "E 1 0.01 run_started 0 -1 0 0 0\n" + "B 1 0.01 1 0.025 0\n" + kInput2 +
              "E 2 0.015 intercepted 1 3 0 0.296 0.33800000000000002\n" +
              "P 2 0.02 2 0.01 0.01 0.01 0 0 0.0001 0.0002 0.0003 0.0004 0\n" +
              "N 2 0.02 stop (finished): base STOP sent, arm held at its present position\n");
    write(folder.path() + "/summary.json", "{}\n");
    write(folder.path() + "/config.toml", "[fiducials]\n");
    const RunLogContents log = read_run_log(folder.path());
    THEN("it is complete and holds each record as written") {
      CHECK(log.complete());
      REQUIRE(log.inputs.size() == 2);
      CHECK(log.inputs[0].inputs.base.position.x() == 0.125);
      REQUIRE(log.inputs[0].inputs.edges.size() == 1);
      CHECK(log.inputs[0].inputs.edges[0].rising);
      CHECK(log.inputs[1].stepped);
      REQUIRE(log.events.size() == 2);
      CHECK(log.events[0].fiducial == -1);  // the log's 0: no fiducial
      CHECK(log.events[1].kind == "intercepted");
      CHECK(log.events[1].fiducial == 0);  // the log's fiducial 1, the mission's index 0
      CHECK(log.events[1].point == 3);
      CHECK(log.events[1].position.y() == 0.338);
      CHECK(log.events[1].line == 7);
      REQUIRE(log.loop_statistics.size() == 1);
      CHECK(log.loop_statistics[0].work_max == 0.0004);
      REQUIRE(log.epoch_monotonic_s.has_value());
      CHECK(*log.epoch_monotonic_s == 1234.5);
      CHECK(log.outcome() == "finished");
      CHECK(log.config_text.has_value());
    }
  }
}

SCENARIO("a killed run's folder gives what it holds, marked incomplete") {
  GIVEN("a log cut inside its third line, with no summary") {
    test::TemporaryFolder folder;
    const std::string second(kInput2);
    write(folder.path() + "/events.log",
          std::string(kHeader) + kInput1 + second.substr(0, second.size() / 2));
    const RunLogContents log = read_run_log(folder.path());
    THEN("the complete lines are read and each gap is named") {
      CHECK_FALSE(log.complete());
      CHECK(log.inputs.size() == 1);
      REQUIRE(log.damage.size() == 3);
      CHECK_THAT(log.damage[0], Contains("ends inside a line") && Contains("at line 3"));
      CHECK_THAT(log.damage[1], Contains("no summary.json"));
      CHECK_THAT(log.damage[2], Contains("no stop note"));
      CHECK(log.outcome().empty());
    }
  }
  GIVEN("a record that does not parse in the middle") {
    test::TemporaryFolder folder;
    write(folder.path() + "/events.log",
          std::string(kHeader) + "E 1 0.01 run_started -1\n" + kInput2);
    const RunLogContents log = read_run_log(folder.path());
    THEN("it is left out and named by its line") {
      CHECK(log.events.empty());
      CHECK(log.inputs.size() == 1);
      CHECK_THAT(log.damage[0], Contains("events.log:2: not a v2 record"));
    }
  }
}

SCENARIO("a device fault read in a cycle marks that cycle as not stepped") {
  GIVEN("an F line straight after its cycle's I line (README: Replay)") {
    test::TemporaryFolder folder;
    write(folder.path() + "/events.log", std::string(kHeader) + kInput1 +
                                             "E 1 0.01 run_started 0 -1 0 0 0\n" + kInput2 +
                                             "F 2 0.02 arm no reply from servo 3\n");
    const RunLogContents log = read_run_log(folder.path());
    THEN("cycle 1 was stepped, cycle 2 was not, and the fault keeps its message") {
      REQUIRE(log.inputs.size() == 2);
      CHECK(log.inputs[0].stepped);
      CHECK_FALSE(log.inputs[1].stepped);
      REQUIRE(log.faults.size() == 1);
      CHECK(log.faults[0].device == "arm");
      CHECK(log.faults[0].message == "no reply from servo 3");
    }
  }
}

SCENARIO("the world's truth is looked up by CLOCK_MONOTONIC time") {
  GIVEN("two poses 1 s apart and a last line the simulator did not finish") {
    test::TemporaryFolder folder;
    write(folder.path() + "/world-truth.txt",
          "# fidseek-sim world truth v1: scenario s.toml seed 1\nfiducial 0 0.3 0.34\n"
          "pose 10.0 0 0 0\npose 11.0 1 2 0\nedge 10.5 1 0\npose 12.0 5");
    WorldTruth truth;
    std::string error;
    REQUIRE(read_world_truth(folder.path() + "/world-truth.txt", truth, error));
    THEN("positions interpolate linearly inside the span and not outside it") {
      CHECK(truth.poses.size() == 2);
      CHECK(truth.edges.size() == 1);
      Vec2 p;
      REQUIRE(true_position_at(truth, 10.25, p));
      CHECK(p.x() == 0.25);
      CHECK(p.y() == 0.5);
      CHECK_FALSE(true_position_at(truth, 11.5, p));
      CHECK_FALSE(true_position_at(truth, 9.0, p));
    }
  }
}

}  // namespace
}  // namespace fidseek::sim
