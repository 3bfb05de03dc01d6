// The firmware's TOML reader goes through the boundary: the inputs give file:line:column.
#include <catch2/catch.hpp>
#include <string>

#include "firmware/config_file.hpp"

namespace {

std::string config_error(const std::string& text) {
  try {
    static_cast<void>(fidseek::firmware::load_config_text(text, "robot.toml"));
  } catch (const fidseek::firmware::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

SCENARIO("the configuration reader refuses the inputs that reach toml++'s defects") {
  CHECK(config_error("[fiducials]\nx\xc3\xa9 = 1\n") ==
        "robot.toml:2:2: not valid TOML: character U+00E9 outside a string or comment (TOML "
        "allows only ASCII there)");
  CHECK(config_error("[=") ==
        "robot.toml:1:2: not valid TOML: table header: expected a table name after '['");
}
