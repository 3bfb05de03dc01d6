// The summary's "loop" object carries the jitter quantiles and the loop's scheduling.
#include <catch2/catch.hpp>
#include <string>

#include "firmware/run_summary.hpp"

using fidseek::firmware::CycleStatistics;
using fidseek::firmware::format_summary_json;
using fidseek::firmware::RunOutcome;
using fidseek::firmware::RunSummary;

SCENARIO("the summary reports jitter p50, p99 and max and how the loop was scheduled") {
  GIVEN("the four hand-timed cycles of cycle_statistics_test: deviations 0.1, 1.4, 1.4 ms") {
    CycleStatistics s(0.010);
    s.record(0.000, 0.0002, 0.0012);
    s.record(0.010, 0.0101, 0.0121);
    s.record(0.020, 0.0215, 0.0335);
    s.record(0.030, 0.0301, 0.0306);
    RunSummary summary;
    summary.outcome = RunOutcome::kFinished;
    summary.statistics = &s;
    summary.scheduling = "SCHED_FIFO 80, memory locked";
    char text[4096];
    const std::size_t n = format_summary_json(summary, text, sizeof text);
    const std::string json(text, n);
    THEN("p50 (2nd of 3) and p99 (3rd) are 1.4 ms, the maximum 1.4 ms, then the scheduling") {
      CHECK(json.find("\"jitter_p50_s\": 0.0014, \"jitter_p99_s\": 0.0014, "
                      "\"jitter_max_s\": 0.0014,") != std::string::npos);
      CHECK(json.find("\"overruns\": 1, \"scheduling\": \"SCHED_FIFO 80, memory locked\"}") !=
            std::string::npos);
    }
    WHEN("the scheduling is not known (a start-up failure has no loop)") {
      summary.scheduling = nullptr;
      const std::string bare(text, format_summary_json(summary, text, sizeof text));
      THEN("the loop object ends at the overruns") {
        CHECK(bare.find("\"overruns\": 1}") != std::string::npos);
        CHECK(bare.find("scheduling") == std::string::npos);
      }
    }
  }
}
