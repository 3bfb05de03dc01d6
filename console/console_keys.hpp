#pragma once
// The keys ConsoleModel::handle_key understands: plain character codes, so a test (or a
// headless driver) can press them without a terminal. The ncurses screen passes getch()'s
// value through unchanged; KEY_RESIZE it handles itself.

namespace fidseek::console::keys {

inline constexpr int kEmergencyStop = ' ';     // also 'e' / 'E'
inline constexpr int kEmergencyStopAlt = 'e';  // for terminals where SPACE is awkward
inline constexpr int kStartRun = 'r';
inline constexpr int kToggleMethod = 'm';
inline constexpr int kFaster = '+';  // also '='
inline constexpr int kSlower = '-';  // also '_'
inline constexpr int kAbort = 'a';
inline constexpr int kQuit = 'q';
inline constexpr int kConfirm = 'y';
inline constexpr int kResetEmergencyStop = 'x';  // asks first; y confirms
inline constexpr int kParkArm = 'p';
inline constexpr int kHelp = 'h';  // also '?'
inline constexpr int kZoom = 'z';
inline constexpr int kEscape = 27;

}  // namespace fidseek::console::keys
