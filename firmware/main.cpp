#include <cstdio>

#include "firmware/command_line.hpp"

int main(int argc, char** argv) {
  using namespace fidseek::firmware;
  const Command command = parse_command_line(argc, argv);
  switch (command.kind) {
    case CommandKind::kHelp:
      print_help(argv[0]);
      return 0;
    case CommandKind::kVersion:
      print_version();
      return 0;
    case CommandKind::kError:
      std::fprintf(stderr, "fidseek: unknown argument '%s' (try --help)\n", command.bad_argument);
      return 2;
  }
  return 2;
}
