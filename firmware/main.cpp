// fidseek: the onboard firmware (DESIGN.md "One binary on the robot").
#include <cstdio>
#include <cstring>
#include <exception>

#include "firmware/command_line.hpp"
#include "firmware/config_file.hpp"
#include "firmware/robot_run.hpp"

namespace {

using namespace fidseek::firmware;

FirmwareConfig load(const Command& command) {
  FirmwareConfig config = load_config_file(command.config_path);
  ConfigOverrides overrides;
  if (command.pioneer_port != nullptr) {
    overrides.pioneer_port = command.pioneer_port;
  }
  if (command.cyton_port != nullptr) {
    overrides.cyton_port = command.cyton_port;
  }
  if (command.sensor_socket != nullptr) {
    overrides.sensor_socket = command.sensor_socket;
  }
  if (command.log_dir != nullptr) {
    overrides.log_dir = command.log_dir;
  }
  if (command.method != nullptr) {
    overrides.method = command.method;
  }
  if (command.speed_cm_s > 0.0) {
    overrides.speed_m_s = command.speed_cm_s / 100.0;
  }
  apply_overrides(overrides, config);
  check_assembled(config);
  return config;
}

}  // namespace

int main(int argc, char** argv) {
  const Command command = parse_command_line(argc, argv);
  switch (command.kind) {
    case CommandKind::kHelp:
      print_help(argv[0]);
      return 0;
    case CommandKind::kVersion:
      print_version();
      return 0;
    case CommandKind::kError:
      std::fprintf(stderr, "fidseek: '%s': %s (try --help)\n", command.bad_argument, command.error);
      return kExitUsage;
    case CommandKind::kCheckConfig:
    case CommandKind::kRun:
      break;
  }
  FirmwareConfig config;
  try {
    config = load(command);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fidseek: %s\n", e.what());
    // A bare fidseek: say what it looked for (the strings, not the pointers: identical literals
    // are merged in optimised builds only).
    if (std::strcmp(command.config_path, kDefaultConfigPath) == 0) {
      std::fprintf(stderr,
                   "fidseek: that is the installed default (cmake --install puts it there); "
                   "give another with --config FILE, e.g. --config firmware/fidseek.sim.toml "
                   "against fidseek-sim serve (README.md)\n");
    }
    return kExitConfiguration;
  }
  if (command.kind == CommandKind::kCheckConfig) {
    std::printf("%s: configuration is valid\n", config.source.c_str());
    return 0;
  }
  if (!command.headless) {
    return run_console_session(config);
  }
  return run_on_robot(config, nullptr, stdout);
}
