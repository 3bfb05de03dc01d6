// Fuzz target: the TOML boundary itself in front of the raw library (drivers/toml_input/ +
// toml++ 3.3.0, with its assertions on in the fuzz preset). Invariants: every text
// check_toml_input() lets through parses or throws toml::parse_error naming a line, with no UBSan
// report or assertion. (toml++'s formatter is not used by fidseek and has UB of its own on some
// floats, so no format round trip here.)
#include <toml++/toml.h>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/toml_input/toml_input_check.hpp"
#include "tests/fuzz/fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (fidseek::toml_input::check_toml_input(text)) {
    return 0;  // refused: toml++ never sees it
  }
  try {
    const toml::table root = toml::parse(text, std::string("fuzz.toml"));
    // What the readers do with a table: look keys up and read values of each type.
    std::size_t nodes = 0;
    root.for_each([&nodes](const auto& key, const auto& node) {
      static_cast<void>(key.str().size() + node.source().begin.line);
      ++nodes;
    });
    FUZZ_REQUIRE(root.empty() == (nodes == 0), "for_each does not visit the table's keys");
  } catch (const toml::parse_error& e) {
    FUZZ_REQUIRE(e.source().begin.line >= 1, "a parse error without a line");
  }
  return 0;
}
