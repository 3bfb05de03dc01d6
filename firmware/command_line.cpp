#include "firmware/command_line.hpp"

#include <libserialport.h>

#include <cstdio>
#include <cstring>

#include "algorithms/common/version.hpp"
#include "console/terminal_info.hpp"

namespace fidseek::firmware {

Command parse_command_line(int argc, const char* const* argv) {
  Command command;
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
    command.kind = CommandKind::kError;
    command.bad_argument = arg;
    return command;
  }
  return command;
}

void print_help(const char* program) {
  std::printf(
      "Usage: %s [OPTION]\n"
      "fidseek finds retroreflective fiducials with a moving mobile manipulator\n"
      "(Pioneer 3-DX base, Cyton 1500 arm, photoelectric sensor).\n"
      "\n"
      "Options:\n"
      "  -h, --help     show this help and exit\n"
      "      --version  show the version and the linked libraries, then exit\n",
      program);
}

void print_version() {
  std::printf("fidseek %s\n", version_string());
  std::printf("  %s, libserialport %s\n", console::curses_library_version(),
              sp_get_package_version_string());
}

}  // namespace fidseek::firmware
