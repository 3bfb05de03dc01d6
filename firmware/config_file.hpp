#pragma once
// The firmware's TOML configuration file (firmware/fidseek.example.toml documents every key).
// Start-up only: parsing allocates and reports errors by exception. Every error names the file,
// the line and column, the key and what was expected, e.g.
//
//   /etc/fidseek.toml:12:8: key 'cyton.baud': expected an integer from 9600 to 4500000, found
//   "fast"
//
// A key left out keeps its default; an unknown key is an error (a typo must not silently keep a
// default).

#include <stdexcept>
#include <string>
#include <string_view>

#include "firmware/firmware_config.hpp"

namespace fidseek::firmware {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and checks `path`. Throws ConfigError.
[[nodiscard]] FirmwareConfig load_config_file(const std::string& path);
// Same for text already in memory; `source` names it in messages.
[[nodiscard]] FirmwareConfig load_config_text(std::string_view text, const std::string& source);

// Applies the command line's values (they win over the file). Throws ConfigError naming the
// option for a bad value.
void apply_overrides(const ConfigOverrides& overrides, FirmwareConfig& config);

// Checks what only the assembled configuration can tell (the arm can reach the search height,
// the mission accepts its parameters): builds the mission once. Throws ConfigError.
void check_assembled(const FirmwareConfig& config);

}  // namespace fidseek::firmware
