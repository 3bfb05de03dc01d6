// Fuzz target: the simulator's scenario reader (simulation/world/scenario.cpp) behind the TOML
// boundary. Invariants: the only exception is ScenarioError, every refusal starts with
// "fuzz.toml:LINE:COLUMN: ", a text the boundary refuses is refused at the boundary's position,
// and an accepted scenario has between 1 and kMaxSweepSpeeds speeds, all positive and finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/toml_input/toml_input_check.hpp"
#include "simulation/world/scenario.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/toml_message_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::optional<fidseek::toml_input::TomlInputDefect> defect =
      fidseek::toml_input::check_toml_input(text);
  try {
    const fidseek::sim::Scenario s = fidseek::sim::parse_scenario(text, "fuzz.toml");
    FUZZ_REQUIRE(!defect, "a text the boundary refuses was accepted");
    const std::size_t n = s.experiment.speeds.size();
    FUZZ_REQUIRE(n >= 1 && n <= static_cast<std::size_t>(fidseek::sim::kMaxSweepSpeeds),
                 "speed count out of range");
    for (const double v : s.experiment.speeds) {
      FUZZ_REQUIRE(std::isfinite(v) && v > 0.0, "a speed that is not positive and finite");
    }
  } catch (const fidseek::sim::ScenarioError& e) {
    const std::string message = e.what();
    FUZZ_REQUIRE(fidseek::fuzz::names_file_line_column(message, "fuzz.toml"), message.c_str());
    if (defect) {
      const std::string where =
          "fuzz.toml:" + std::to_string(defect->line) + ":" + std::to_string(defect->column) + ": ";
      FUZZ_REQUIRE(message.rfind(where, 0) == 0, message.c_str());
    }
  }
  return 0;
}
