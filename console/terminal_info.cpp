#include "console/terminal_info.hpp"

#include <ncurses.h>

namespace fidseek::console {

const char* curses_library_version() { return curses_version(); }

}  // namespace fidseek::console
