// Fuzz target: the firmware's TOML configuration reader (firmware/config_file.cpp) behind the
// TOML boundary (drivers/toml_input/). Invariants: the only exception is ConfigError, and every
// refusal starts with "fuzz.toml:LINE:COLUMN: " (or names a key at fuzz.toml:LINE:COLUMN); text the
// boundary refuses is never given to toml++ (the reader reports the boundary's own position).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/toml_input/toml_input_check.hpp"
#include "firmware/config_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/toml_message_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::optional<fidseek::toml_input::TomlInputDefect> defect =
      fidseek::toml_input::check_toml_input(text);
  try {
    static_cast<void>(fidseek::firmware::load_config_text(text, "fuzz.toml"));
    FUZZ_REQUIRE(!defect, "a text the boundary refuses was accepted");
  } catch (const fidseek::firmware::ConfigError& e) {
    const std::string message = e.what();
    FUZZ_REQUIRE(fidseek::fuzz::names_file_line_column(message, "fuzz.toml"), message.c_str());
    if (defect) {
      const std::string where = "fuzz.toml:" + std::to_string(defect->line) + ":" +
                                std::to_string(defect->column) + ": not valid TOML: ";
      FUZZ_REQUIRE(message.rfind(where, 0) == 0, message.c_str());
    }
  }
  return 0;
}
