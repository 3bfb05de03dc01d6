#include "firmware/command_line.hpp"

#include <libserialport.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "algorithms/common/version.hpp"
#include "console/terminal_info.hpp"

namespace fidseek::firmware {

namespace {

Command error(Command command, const char* argument, const char* what) {
  command.kind = CommandKind::kError;
  command.bad_argument = argument;
  command.error = what;
  return command;
}

}  // namespace

Command parse_command_line(int argc, const char* const* argv) {
  Command command;
  command.kind = CommandKind::kRun;
  bool run = false;
  const char* check = nullptr;
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    if (std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0) {
      command.kind = CommandKind::kHelp;
      return command;
    }
    if (std::strcmp(arg, "--version") == 0) {
      command.kind = CommandKind::kVersion;
      return command;
    }
    if (std::strcmp(arg, "--run") == 0) {
      run = true;
      continue;
    }
    if (std::strcmp(arg, "--headless") == 0) {
      command.headless = true;
      continue;
    }
    // Options with a value.
    const char** target = nullptr;
    if (std::strcmp(arg, "--check-config") == 0) {
      target = &check;
    } else if (std::strcmp(arg, "--config") == 0) {
      target = &command.config_path;
    } else if (std::strcmp(arg, "--method") == 0) {
      target = &command.method;
    } else if (std::strcmp(arg, "--pioneer-port") == 0) {
      target = &command.pioneer_port;
    } else if (std::strcmp(arg, "--cyton-port") == 0) {
      target = &command.cyton_port;
    } else if (std::strcmp(arg, "--sensor-socket") == 0) {
      target = &command.sensor_socket;
    } else if (std::strcmp(arg, "--log-dir") == 0) {
      target = &command.log_dir;
    } else if (std::strcmp(arg, "--speed") != 0) {
      return error(command, arg, "unknown argument");
    }
    if (i + 1 >= argc || argv[i + 1][0] == '\0') {
      return error(command, arg, "needs a value");
    }
    const char* value = argv[++i];
    if (target != nullptr) {
      *target = value;
      continue;
    }
    char* end = nullptr;
    const double speed = std::strtod(value, &end);
    if (end == value || *end != '\0' || !std::isfinite(speed) || speed <= 0.0 || speed > 100.0) {
      return error(command, value, "--speed expects a speed in cm/s, > 0 and at most 100");
    }
    command.speed_cm_s = speed;
  }
  if (check != nullptr) {
    command.kind = CommandKind::kCheckConfig;
    command.config_path = check;
    return command;
  }
  // Anything else runs: the console, or one mission with --headless. A bare `fidseek` is the
  // operator's console with the installed configuration.
  static_cast<void>(run);
  command.kind = CommandKind::kRun;
  return command;
}

void print_help(const char* program) {
  std::printf(
      "Usage: %s [OPTION]...\n"
      "fidseek finds retroreflective fiducials with a moving mobile manipulator\n"
      "(Pioneer 3-DX base, Cyton 1500 arm, photoelectric sensor).\n"
      "\n"
      "  %s --check-config FILE           validate a configuration file and exit\n"
      "  %s --headless --run [OPTION]...  run one mission without the console, print the\n"
      "                                   summary as JSON; exit 0 when the mission completed\n"
      "  %s [--run] [OPTION]...           the operator console (the default)\n"
      "\n"
      "Options:\n"
      "  -h, --help            show this help and exit\n"
      "      --version         show the version and the linked libraries, then exit\n"
      "      --config FILE     configuration (default %s)\n"
      "      --method M        stochastic, spiral, bayesian, spiral-filter, bayesian-6dof\n"
      "                        or spiral-6dof (overrides mission.method)\n"
      "      --speed CM_S      base speed in cm/s (overrides mission.speed_m_s)\n"
      "      --pioneer-port P  the base's serial port (overrides pioneer.port)\n"
      "      --cyton-port P    the arm's serial port (overrides cyton.port)\n"
      "      --sensor-socket P the simulator's sensor socket (sets sensor.kind = \"socket\")\n"
      "      --log-dir DIR     run logs go to DIR/<UTC time>-<method>/ (overrides log.dir)\n"
      "\n"
      "Exit status: 0 completed, 1 the run ended without completing, 2 usage,\n"
      "3 configuration error, 4 a device did not come up, 5 the run-log folder cannot be\n"
      "written.\n",
      program, program, program, program, kDefaultConfigPath);
}

void print_version() {
  std::printf("fidseek %s\n", version_string());
  std::printf("  %s, libserialport %s\n", console::curses_library_version(),
              sp_get_package_version_string());
}

}  // namespace fidseek::firmware
