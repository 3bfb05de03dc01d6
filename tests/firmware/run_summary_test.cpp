// The summary of a run whose devices never came up still names what was asked for.
#include <catch2/catch.hpp>
#include <string>

#include "firmware/run_summary.hpp"

using fidseek::firmware::format_summary_json;
using fidseek::firmware::kMaxSummaryLength;
using fidseek::firmware::RunOutcome;
using fidseek::firmware::RunSummary;

SCENARIO("a start-up failure's summary has the method and the other start-up fields") {
  RunSummary s;
  s.outcome = RunOutcome::kDeviceFault;
  s.reason = "start-up: base: /dev/ttyX: no ARCOS connection within 5.0 s";
  s.run_folder = "/var/log/fidseek/20261215T170000Z-stochastic";
  s.method = "stochastic";
  s.speed_m_s = 0.02;
  char buffer[kMaxSummaryLength];
  const std::size_t n = format_summary_json(s, buffer, sizeof buffer);
  REQUIRE(n > 0);
  CHECK(std::string(buffer, n) ==
        "{\"outcome\": \"device-fault\", \"completed\": false, \"method\": \"stochastic\", "
        "\"speed_m_s\": 0.02, \"reason\": \"start-up: base: /dev/ttyX: no ARCOS connection "
        "within 5.0 s\", \"run_folder\": \"/var/log/fidseek/20261215T170000Z-stochastic\", "
        "\"duration_s\": 0, \"cycles\": 0, \"intercepted\": 0, \"fiducials\": [], "
        "\"lost_records\": 0, \"lost_sensor_edges\": 0}\n");
}
