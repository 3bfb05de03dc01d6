#pragma once
// The firmware's command line: parsed by hand so the static binary needs no extra library.

namespace fidseek::firmware {

enum class CommandKind { kHelp, kVersion, kError };

struct Command {
  CommandKind kind = CommandKind::kHelp;
  const char* bad_argument = nullptr;  // set for kError
};

Command parse_command_line(int argc, const char* const* argv);
void print_help(const char* program);
void print_version();

}  // namespace fidseek::firmware
