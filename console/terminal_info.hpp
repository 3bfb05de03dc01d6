#pragma once

namespace fidseek::console {

// Version of the ncurses library linked into this binary, e.g. "ncurses 6.4.20221231".
const char* curses_library_version();

}  // namespace fidseek::console
