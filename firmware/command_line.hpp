#pragma once
// The firmware's command line: parsed by hand so the static binary needs no extra library.
// Values point into argv (no copies).

namespace fidseek::firmware {

enum class CommandKind {
  kHelp,
  kVersion,
  kCheckConfig,  // --check-config FILE
  kRun,          // --run [--headless] ...
  kError,
};

// Where `cmake --install` puts the configuration (<sysconfdir>/fidseek/fidseek.toml, set by
// firmware/CMakeLists.txt from GNUInstallDirs), so the installed binary finds it unasked.
#ifndef FIDSEEK_DEFAULT_CONFIG
#define FIDSEEK_DEFAULT_CONFIG "/etc/fidseek/fidseek.toml"
#endif
inline constexpr const char* kDefaultConfigPath = FIDSEEK_DEFAULT_CONFIG;

struct Command {
  CommandKind kind = CommandKind::kHelp;
  const char* bad_argument = nullptr;  // kError: the argument at fault
  const char* error = nullptr;         // kError: what is wrong with it
  bool headless = false;
  const char* config_path = kDefaultConfigPath;
  const char* method = nullptr;
  double speed_cm_s = -1.0;  // --speed, cm/s; negative: not given
  const char* pioneer_port = nullptr;
  const char* cyton_port = nullptr;
  const char* sensor_socket = nullptr;
  const char* log_dir = nullptr;
};

Command parse_command_line(int argc, const char* const* argv);
void print_help(const char* program);
void print_version();

}  // namespace fidseek::firmware
